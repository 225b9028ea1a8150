"""Kubernetes manifests: schema-valid (strict) and shaped for a stateless scale-out."""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import sys

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
MANIFESTS = sorted((ROOT / "deploy").glob("*.yaml"))


def load() -> dict:
    documents = [d for path in MANIFESTS for d in yaml.safe_load_all(path.read_text()) if d]
    kinds = {d["kind"]: d for d in documents}
    # the service's own Deployment (the Dask scheduler's and workers' are in their files)
    kinds["Deployment"] = next(d for d in documents if d["kind"] == "Deployment"
                               and d["metadata"]["name"] == "suspension-attitude")
    return kinds


def test_manifests_validate_strictly():
    tool = shutil.which("kubernetes-validate", path=str(pathlib.Path(sys.executable).parent))
    assert tool, "kubernetes-validate is a test dependency"
    run = subprocess.run([tool, "--strict", *map(str, MANIFESTS)], capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    assert run.stdout.count("passed") == len(MANIFESTS)


def test_deployment_is_a_hardened_horizontal_deployment():
    kinds = load()
    assert {"Deployment", "Service", "HorizontalPodAutoscaler", "PodDisruptionBudget"} <= set(kinds)
    deployment = kinds["Deployment"]
    assert deployment["spec"]["replicas"] >= 2
    pod = deployment["spec"]["template"]["spec"]
    assert pod["securityContext"]["runAsNonRoot"] is True
    container = pod["containers"][0]
    assert container["readinessProbe"]["httpGet"]["path"] == "/readyz"
    assert container["livenessProbe"]["httpGet"]["path"] == "/healthz"
    for kind in ("requests", "limits"):
        assert {"cpu", "memory"} <= set(container["resources"][kind])
    env = {e["name"]: e.get("value") for e in container["env"]}
    pre_stop = int(container["lifecycle"]["preStop"]["exec"]["command"][-1])
    drain = float(env["ATTITUDE_DRAIN_SECONDS"])
    graceful = float(env["ATTITUDE_GRACEFUL_SHUTDOWN_SECONDS"])
    assert pod["terminationGracePeriodSeconds"] > pre_stop + drain + graceful
    assert kinds["HorizontalPodAutoscaler"]["apiVersion"] == "autoscaling/v2"
    assert kinds["HorizontalPodAutoscaler"]["spec"]["minReplicas"] >= 2
    assert kinds["PodDisruptionBudget"]["spec"]["minAvailable"] >= 1
    assert container["image"].startswith("suspension-attitude:")


def mebibytes(quantity: str) -> float:
    units = {"Ki": 2**-10, "Mi": 1, "Gi": 2**10}
    return float(quantity[:-2]) * units[quantity[-2:]]


def test_the_memory_budget_fits_the_memory_limit():
    """The sizing rule of docs/operations.md, with the costs measured there
    (scripts/measure_costs.py): the process tree under 0.8 of the limit with every
    worker's budget full, a worker idle at 65 MiB, gunicorn's master at 40 MiB, 100 MiB
    per worker for what admission does not hold."""
    from service.settings import Settings

    container = load()["Deployment"]["spec"]["template"]["spec"]["containers"][0]
    env = {e["name"]: e.get("value") for e in container["env"]}
    limit = mebibytes(container["resources"]["limits"]["memory"])
    workers = int(env["ATTITUDE_WORKERS"])
    budget = int(env.get("ATTITUDE_MEMORY_IN_FLIGHT_MIB", Settings().memory_in_flight_mib))
    allowed = (0.8 * limit - 40) / workers - 65 - 100
    assert budget <= allowed, (budget, allowed)
    assert Settings().memory_in_flight_mib <= allowed
    # the tree with the budget full stays under issue 19's bound of 1.2 GiB
    assert 40 + workers * (65 + 100 + budget) <= 1.2 * 1024
    assert "ATTITUDE_POINTS_IN_FLIGHT" not in env     # the old unit: points
    # gunicorn waits for the drain and the graceful shutdown (+2 s) inside the grace period
    pre_stop = int(container["lifecycle"]["preStop"]["exec"]["command"][-1])
    pod = load()["Deployment"]["spec"]["template"]["spec"]
    assert pod["terminationGracePeriodSeconds"] > pre_stop + float(
        env["ATTITUDE_DRAIN_SECONDS"]) + float(env["ATTITUDE_GRACEFUL_SHUTDOWN_SECONDS"]) + 2
