"""Kubernetes manifests: schema-valid (strict) and shaped for a stateless scale-out."""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import sys

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
MANIFESTS = sorted((ROOT / "deploy").glob("*.yaml"))


def load() -> dict:
    documents = [d for path in MANIFESTS for d in yaml.safe_load_all(path.read_text()) if d]
    return {d["kind"]: d for d in documents}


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
    env = {e["name"]: e["value"] for e in container["env"]}
    pre_stop = int(container["lifecycle"]["preStop"]["exec"]["command"][-1])
    drain = float(env["ATTITUDE_DRAIN_SECONDS"])
    graceful = float(env["ATTITUDE_GRACEFUL_SHUTDOWN_SECONDS"])
    assert pod["terminationGracePeriodSeconds"] > pre_stop + drain + graceful
    assert kinds["HorizontalPodAutoscaler"]["apiVersion"] == "autoscaling/v2"
    assert kinds["HorizontalPodAutoscaler"]["spec"]["minReplicas"] >= 2
    assert kinds["PodDisruptionBudget"]["spec"]["minAvailable"] >= 1
    assert container["image"].startswith("suspension-attitude:")
