#!/usr/bin/env python3
"""Writes the load test's request bodies into a folder, derived from clients/examples:
coefficients_request.json (the reference coefficients request at 11 reduced frequencies) and
job_request.json (the blade-0 stagger-30 march shortened to 200 steps)."""
import json
import pathlib
import sys

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "clients" / "examples"


def main(folder):
    out = pathlib.Path(folder)
    coefficients = json.loads((EXAMPLES / "coefficients_reference.json").read_text())
    coefficients["reduced_frequencies"]["count"] = 11
    (out / "coefficients_request.json").write_text(json.dumps(coefficients))
    job = json.loads((EXAMPLES / "blade0_stagger30.json").read_text())
    job["time"] = {"end": 0.005, "steps": 200}
    (out / "job_request.json").write_text(json.dumps(job))


if __name__ == "__main__":
    main(sys.argv[1])
