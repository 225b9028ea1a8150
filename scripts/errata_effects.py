"""Numerical effect of each erratum of the paper on its own Table 1 case.

Evaluates the equations as printed against the corrected model for Table 1's
vehicles at Fx = -9000 N (0.6 g of 15 000 N), dX/dZ|1 = -0.5, dX/dZ|2 = +0.5 and
lambda = 1.5 unless a row says otherwise, and prints the Markdown table that
docs/ERRATA.md holds between its markers (``--check``: fail if the file differs).
"""

from __future__ import annotations

import math
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from service.model.attitude import STANDARD_GRAVITY, steady_state  # noqa: E402
from service.model.paper import PITCH_INERTIA, TABLE1, WEIGHT, table1_vehicle  # noqa: E402
from service.model.params import Load  # noqa: E402

FX, X1, X2, LAM = -9000.0, -0.5, 0.5, 1.5
BEGIN, END = "<!-- errata-effects:begin -->", "<!-- errata-effects:end -->"


def correct(system, lam=LAM, x1=X1, x2=X2):
    return steady_state(table1_vehicle(system, x1, x2), Load.split(FX, force_ratio=lam))


def params(system):
    t = TABLE1[system]
    return (t["a"], t["b"], t["a"] + t["b"], t["cg_height"], t["front_stiffness"],
            t["rear_stiffness"], t["coupling_stiffness"])


def solve(k, q):
    z, theta = np.linalg.solve(np.array(k, float), np.array(q, float))
    return z, theta


def rows():
    out = []
    a, b, L, h, k1, k2, kc = params("conventional")

    # 1. lambda swap: eq. (11) puts Fx1 = Fx/(1+lambda)
    lam = 1.7
    good = correct("conventional", lam)
    swapped = correct("conventional", 1 / lam)
    out.append(("1", "eq. (11): Fx1 = Fx/(1+lambda)", "conventional, lambda = 1.7: pitch",
                f"{math.degrees(swapped['pitch']):.3f} deg",
                f"{math.degrees(good['pitch']):.3f} deg"))

    # 2. eq. (8): +a Fx1 dX/dZ|1 instead of -a
    load = Load.split(FX, force_ratio=LAM)
    fx1, fx2 = load.front_force, load.rear_force
    k = [[k1 + k2, -a * k1 + b * k2], [-a * k1 + b * k2, a * a * k1 + b * b * k2]]
    q_printed = [fx1 * X1 + fx2 * X2, a * fx1 * X1 + b * fx2 * X2 + FX * h]
    _, theta_printed = solve(k, q_printed)
    good = correct("conventional")
    out.append(("2", "eq. (8): +a Fx1 dX/dZ|1", "conventional: pitch",
                f"{math.degrees(theta_printed):.3f} deg", f"{math.degrees(good['pitch']):.3f} deg"))

    # 3. eqs. (14), (15) lack L
    out.append(("3", "eqs. (14), (15) without L", "conventional: front / rear effectiveness",
                f"{good['front_effectiveness'] / L:.2f} % / {good['rear_effectiveness'] / L:.2f} %",
                f"{good['front_effectiveness']:.2f} % / {good['rear_effectiveness']:.2f} %"))

    a, b, L, h, k1, k2, kc = params("coupled")
    good = correct("coupled")
    q = [fx1 * X1 + fx2 * X2, -a * fx1 * X1 + b * fx2 * X2 + FX * h]

    # 4. eq. (16): F_z2 = 2K2 (Z + a theta) + 1K2 (Z - a theta)
    # vertical: F1 + F2, moment: -a F1 + b F2, with F1 = K1 (Z - a th) + Kc (Z + b th)
    f1 = np.array([k1 + kc, -a * k1 + b * kc])
    f2 = np.array([k2 + kc, a * k2 - a * kc])
    _, theta16 = solve([f1 + f2, -a * f1 + b * f2], q)
    out.append(("4", "eq. (16): 2K2 (Z + a theta)", "coupled: pitch",
                f"{math.degrees(theta16):.3f} deg", f"{math.degrees(good['pitch']):.3f} deg"))

    # 5. eq. (18) as printed: Kc terms without their lever arms
    moment = [-a * k1 + kc + b * k2 + kc, a * a * k1 + b * kc + b * b * k2 - a * kc]
    _, theta18 = solve([[k1 + k2 + 2 * kc, -a * k1 + b * k2 + (b - a) * kc], moment], q)
    out.append(("5", "eq. (18): 1K2 terms without a, b", "coupled: pitch",
                f"{math.degrees(theta18):.3f} deg", f"{math.degrees(good['pitch']):.3f} deg"))

    # 6. eq. (19): entry (1,2) without (b - a) 1K2, RHS without lambda
    k19 = [[k1 + k2 + 2 * kc, -a * k1 + b * k2],
           [-a * k1 + b * k2 + (b - a) * kc, a * a * k1 + b * b * k2 - 2 * a * b * kc]]
    q19 = [(X1 + X2) * FX / (1 + LAM),
           (-a * X1 + b * X2 + h * (1 + LAM)) * FX / (1 + LAM)]
    z19, theta19 = solve(k19, q19)
    good_p = correct("coupled", 1 / LAM)                   # same forces, correct physics
    out.append(("6", "eq. (19) as printed", "coupled, lambda = 1.5 (paper's sense): bounce / pitch",
                f"{z19 * 1000:.2f} mm / {math.degrees(theta19):.3f} deg",
                f"{good_p['bounce'] * 1000:.2f} mm / {math.degrees(good_p['pitch']):.3f} deg"))

    # 7. eqs. (20), (21): dX/dZ|2 terms without lambda; (21) -(K2 - 1K2) dX/dZ|1
    det = k1 * k2 - kc * kc
    theta21 = FX * (((k1 + kc) * X2 - (k2 - kc) * X1) / ((1 + LAM) * L * det)
                    + h * (k1 + k2 + 2 * kc) / (L * L * det))
    z20 = FX * (((a * k1 - b * kc) * X2 + (b * k2 - a * kc) * X1) / ((1 + LAM) * L * det)
                + h * (a * k1 - b * k2 - (b - a) * kc) / (L * L * det))
    out.append(("7", "eqs. (20), (21) as printed",
                "coupled, lambda = 1.5 (paper's sense): bounce / pitch",
                f"{z20 * 1000:.2f} mm / {math.degrees(theta21):.3f} deg",
                f"{good_p['bounce'] * 1000:.2f} mm / {math.degrees(good_p['pitch']):.3f} deg"))

    # 8. eqs. (23), (24) as printed
    e23 = -(k1 + k2) * L * X1 / (h * (1 + LAM) * (k1 + k2 - 2 * k2)) * 100
    e24 = (k1 + k2) * X2 / (h * (1 + LAM) * (k1 + k2 - 2 * k2)) * 100
    out.append(("8", "eqs. (23), (24) as printed",
                "coupled, lambda = 1.5 (paper's sense): front / rear effectiveness",
                f"{e23:.2f} % / {e24:.2f} %",
                f"{good_p['front_effectiveness']:.2f} % / {good_p['rear_effectiveness']:.2f} %"))

    # 9. I_y read as kg m^2
    mass = WEIGHT / STANDARD_GRAVITY
    a, b = TABLE1["conventional"]["a"], TABLE1["conventional"]["b"]
    out.append(("9", "I_y = 25400 read as kg m^2", "radius of gyration / dynamic index I_y/(M a b)",
                f"{math.sqrt(25400 / mass):.2f} m / {25400 / (mass * a * b):.2f}",
                f"{math.sqrt(PITCH_INERTIA / mass):.2f} m / {PITCH_INERTIA / (mass * a * b):.2f}"))

    # 10. Table 2's forces
    out.append(("10", "Table 2's axle forces", "total braking force of row 4",
                "600 + 400 = 1000 N", f"{-FX:.0f} N (0.6 g of {WEIGHT:.0f} N); ratios only"))
    return out


def table() -> str:
    lines = [BEGIN,
             "| erratum | as printed | quantity | printed gives | correct |",
             "|---|---|---|---|---|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows()]
    lines.append(END)
    return "\n".join(lines)


def main(argv):
    path = ROOT / "docs" / "ERRATA.md"
    text = path.read_text()
    start, stop = text.index(BEGIN), text.index(END) + len(END)
    updated = text[:start] + table() + text[stop:]
    if "--check" in argv:
        if updated != text:
            print("docs/ERRATA.md is stale: run python scripts/errata_effects.py", file=sys.stderr)
            return 1
        return 0
    path.write_text(updated)
    print(table())
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
