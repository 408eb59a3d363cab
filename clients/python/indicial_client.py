#!/usr/bin/env python3
"""Client for the indicial service (Python standard library only).

As a library:

    from indicial_client import Client
    client = Client("http://127.0.0.1:8080")
    job = client.submit_job(request)
    client.wait(job["id"], timeout=600)
    result = client.result(job["id"])

As a command line tool (request documents as in clients/examples, "-" reads stdin):

    python3 indicial_client.py [--url URL] march job.json --wait
    python3 indicial_client.py coefficients req.json
    python3 indicial_client.py fit req.json
    python3 indicial_client.py stability req.json
    python3 indicial_client.py forces req.json
    python3 indicial_client.py health

The default URL is $INDICIAL_URL, else http://127.0.0.1:8080. Errors from the service
(RFC 9457 problem documents) are printed to stderr and the exit status is 1.
"""

import argparse
import json
import os
import sys
import time
import urllib.error
import urllib.parse
import urllib.request

DEFAULT_URL = "http://127.0.0.1:8080"
FINISHED = ("succeeded", "failed", "cancelled")


class ProblemError(Exception):
    """A 4xx/5xx answer; `problem` is the RFC 9457 problem document."""

    def __init__(self, status, problem, retry_after=None):
        self.status = status
        self.problem = problem
        self.retry_after = retry_after
        super().__init__(self.__str__())

    def __str__(self):
        title = self.problem.get("title") or "HTTP error"
        lines = ["{} {}".format(self.status, title)]
        errors = self.problem.get("errors") or []
        for error in errors:
            pointer = error.get("pointer", "")
            lines.append("  {}: {}".format(pointer or "(body)", error.get("message", "")))
        detail = self.problem.get("detail")
        if detail and not errors:
            lines.append("  " + detail)
        return "\n".join(lines)


class JobFailedError(Exception):
    """A job that finished without succeeding; `job` is its resource."""

    def __init__(self, job):
        self.job = job
        super().__init__("job {} {}: {}".format(job.get("id"), job.get("status"),
                                                job.get("error") or "no result"))


def _retry_after_seconds(headers):
    """Retry-After as seconds (the service sends delta-seconds), or None."""
    value = headers.get("Retry-After") if headers is not None else None
    try:
        return max(0.0, float(value)) if value is not None else None
    except ValueError:
        return None


def _problem_from(status, reason, content_type, body):
    if "json" in (content_type or ""):
        try:
            document = json.loads(body.decode("utf-8"))
            if isinstance(document, dict):
                return document
        except ValueError:
            pass
    return {"type": "about:blank", "title": reason or "HTTP error", "status": status,
            "detail": body.decode("utf-8", "replace").strip()}


class Client:
    """One method per route of the service; JSON documents in and out as dicts."""

    def __init__(self, base_url=None, timeout=60.0, sleep=time.sleep):
        self.base_url = (base_url or os.environ.get("INDICIAL_URL") or DEFAULT_URL).rstrip("/")
        self.timeout = timeout
        self._sleep = sleep

    def url(self, path, query=None):
        query = {k: v for k, v in (query or {}).items() if v is not None}
        suffix = "?" + urllib.parse.urlencode(query) if query else ""
        return self.base_url + path + suffix

    def request(self, method, path, body=None, query=None):
        """Returns (status, headers, body bytes); raises ProblemError on 4xx/5xx."""
        data = None
        headers = {"Accept": "application/json, application/problem+json, */*"}
        if body is not None:
            data = json.dumps(body).encode("utf-8")
            headers["Content-Type"] = "application/json"
        req = urllib.request.Request(self.url(path, query), data=data, headers=headers,
                                     method=method)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as response:
                return response.status, response.headers, response.read()
        except urllib.error.HTTPError as error:
            payload = error.read()
            problem = _problem_from(error.code, error.reason,
                                    error.headers.get("Content-Type"), payload)
            raise ProblemError(error.code, problem, _retry_after_seconds(error.headers)) from None

    def _json(self, method, path, body=None, query=None):
        _, _, payload = self.request(method, path, body, query)
        return json.loads(payload.decode("utf-8"))

    # Synchronous computations.
    def coefficients(self, request):
        return self._json("POST", "/v1/coefficients", request)

    def fit(self, request):
        return self._json("POST", "/v1/fits", request)

    def get_fit(self, fit_id):
        return self._json("GET", "/v1/fits/" + urllib.parse.quote(fit_id, safe=""))

    def list_fits(self, cursor=None, limit=None):
        return self._json("GET", "/v1/fits", query={"cursor": cursor, "limit": limit})

    def stability(self, request):
        return self._json("POST", "/v1/stability", request)

    def forces(self, request):
        return self._json("POST", "/v1/forces", request)

    # Jobs.
    def submit_job(self, request):
        return self._json("POST", "/v1/jobs", request)

    def job(self, job_id):
        return self._json("GET", self._job_path(job_id))

    def list_jobs(self, cursor=None, limit=None):
        return self._json("GET", "/v1/jobs", query={"cursor": cursor, "limit": limit})

    def wait(self, job_id, timeout=600.0, poll=0.5):
        """Polls until the job has finished (honouring Retry-After); returns the job resource.

        Raises TimeoutError when it is still queued or running after `timeout` seconds.
        """
        deadline = time.monotonic() + timeout
        while True:
            _, headers, payload = self.request("GET", self._job_path(job_id))
            job = json.loads(payload.decode("utf-8"))
            if job.get("status") in FINISHED:
                return job
            delay = _retry_after_seconds(headers)
            delay = poll if delay is None else delay
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError("job {} still {} after {} s".format(
                    job_id, job.get("status"), timeout))
            self._sleep(min(delay, remaining))

    def result(self, job_id):
        return self._json("GET", self._job_path(job_id) + "/result")

    def plot(self, job_id):
        """The job's time histories as SVG text."""
        _, _, payload = self.request("GET", self._job_path(job_id) + "/plot.svg")
        return payload.decode("utf-8")

    def cancel(self, job_id):
        return self._json("DELETE", self._job_path(job_id))

    # Operations.
    def health(self):
        return self._json("GET", "/v1/health")

    def limits(self):
        return self._json("GET", "/v1/limits")

    def openapi(self):
        return self._json("GET", "/v1/openapi.json")

    @staticmethod
    def _job_path(job_id):
        return "/v1/jobs/" + urllib.parse.quote(job_id, safe="")


def build_parser():
    parser = argparse.ArgumentParser(prog="indicial_client.py",
                                     description="Client for the indicial service.")
    parser.add_argument("--url", default=None,
                        help="service URL (default $INDICIAL_URL or {})".format(DEFAULT_URL))
    parser.add_argument("--timeout", type=float, default=600.0,
                        help="seconds to wait for a job with --wait (default 600)")
    commands = parser.add_subparsers(dest="command", required=True)
    march = commands.add_parser("march", help="submit a time-marching job")
    march.add_argument("request", help="job request JSON file, - for stdin")
    march.add_argument("--wait", action="store_true",
                       help="wait for the job and print its result instead of the job")
    for name, what in (("coefficients", "frequency-domain coefficients"),
                       ("fit", "fitted indicial functions"),
                       ("stability", "aeroelastic eigenvalues"),
                       ("forces", "forces for prescribed motion")):
        command = commands.add_parser(name, help=what)
        command.add_argument("request", help="request JSON file, - for stdin")
    for name, what in (("job", "status of a job"), ("result", "result of a succeeded job"),
                       ("cancel", "cancel a queued or running job")):
        commands.add_parser(name, help=what).add_argument("id", help="job id")
    commands.add_parser("jobs", help="list jobs")
    commands.add_parser("fits", help="list stored fits")
    commands.add_parser("health", help="liveness and database")
    commands.add_parser("limits", help="configured limits")
    return parser


def read_request(path, stdin=None):
    if path == "-":
        return json.load(stdin or sys.stdin)
    with open(path, encoding="utf-8") as handle:
        return json.load(handle)


def run(args, client):
    """Executes a parsed command line; returns the document to print."""
    command = args.command
    if command == "march":
        job = client.submit_job(read_request(args.request))
        if not args.wait:
            return job
        job = client.wait(job["id"], timeout=args.timeout)
        if job["status"] != "succeeded":
            raise JobFailedError(job)
        return client.result(job["id"])
    if command in ("coefficients", "fit", "stability", "forces"):
        return getattr(client, command)(read_request(args.request))
    if command in ("job", "result", "cancel"):
        return getattr(client, command)(args.id)
    return {"jobs": client.list_jobs, "fits": client.list_fits, "health": client.health,
            "limits": client.limits}[command]()


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        document = run(args, Client(args.url))
    except ProblemError as error:
        print(error, file=sys.stderr)
        return 1
    except (JobFailedError, OSError, ValueError) as error:
        print("indicial_client: {}".format(error), file=sys.stderr)
        return 1
    json.dump(document, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
