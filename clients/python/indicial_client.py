#!/usr/bin/env python3
"""Client for the indicial service (Python standard library only).

Install it with `pip install ./clients/python` (the command `indicial-client`), or run this
file as it is. As a library:

    from indicial_client import Client
    client = Client("http://127.0.0.1:8080")
    job = client.submit_job(request)
    client.wait(job["id"], timeout=600)
    result = client.result(job["id"])             # the JSON document as a dict
    csv_text = client.result_bytes(job["id"], "csv").decode()
    arrays = client.result_arrays(job["id"])      # NumPy arrays t, h, ... (needs numpy)

As a command line tool (request documents as in clients/examples, "-" reads stdin):

    indicial-client [--url URL] march job.json --wait
    indicial-client coefficients req.json
    indicial-client fit req.json
    indicial-client stability req.json
    indicial-client forces req.json
    indicial-client jobs --limit 5
    indicial-client result JOB_ID --format csv -o result.csv
    indicial-client plot JOB_ID -o plot.svg [--forces]
    indicial-client health

The default URL is $INDICIAL_URL, else http://127.0.0.1:8080; $INDICIAL_TOKEN, when set, is sent
as the API token (Authorization: Bearer). Documents are printed as
compact JSON (--pretty indents them). While `march --wait` waits, a progress line is drawn
on stderr when it is a terminal. Errors from the service (RFC 9457 problem documents) are
printed to stderr and the exit status is 1; a closed output pipe ends the command quietly
with status 141, as a shell tool killed by SIGPIPE.
"""

import argparse
import io
import json
import os
import sys
import time
import urllib.error
import urllib.parse
import urllib.request

DEFAULT_URL = "http://127.0.0.1:8080"
FINISHED = ("succeeded", "failed", "cancelled")
# The forms of a job result (GET /v1/jobs/{id}/result), by the name --format takes.
RESULT_MEDIA_TYPES = {"json": "application/json", "csv": "text/csv", "npz": "application/x-npz"}
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE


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

    def __init__(self, base_url=None, timeout=60.0, sleep=time.sleep, token=None):
        self.base_url = (base_url or os.environ.get("INDICIAL_URL") or DEFAULT_URL).rstrip("/")
        # The API token sent as "Authorization: Bearer ..." when the service takes tokens.
        self.token = token or os.environ.get("INDICIAL_TOKEN") or None
        self.timeout = timeout
        self._sleep = sleep

    def url(self, path, query=None):
        query = {k: v for k, v in (query or {}).items() if v is not None}
        suffix = "?" + urllib.parse.urlencode(query) if query else ""
        return self.base_url + path + suffix

    def request(self, method, path, body=None, query=None,
                accept="application/json, application/problem+json, */*"):
        """Returns (status, headers, body bytes); raises ProblemError on 4xx/5xx."""
        data = None
        headers = {"Accept": accept}
        if self.token:
            headers["Authorization"] = "Bearer " + self.token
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

    def flutter(self, request):
        return self._json("POST", "/v1/flutter", request)

    def forced_response(self, request):
        return self._json("POST", "/v1/forced-response", request)

    # Jobs.
    def submit_job(self, request):
        return self._json("POST", "/v1/jobs", request)

    def job(self, job_id):
        return self._json("GET", self._job_path(job_id))

    def list_jobs(self, cursor=None, limit=None):
        return self._json("GET", "/v1/jobs", query={"cursor": cursor, "limit": limit})

    def wait(self, job_id, timeout=600.0, poll=0.5, on_progress=None):
        """Polls until the job has finished (honouring Retry-After); returns the job resource.

        `on_progress(job)` is called with the job resource after every poll. Raises
        TimeoutError when it is still queued or running after `timeout` seconds.
        """
        return self._wait(self._job_path(job_id), timeout, poll, on_progress)

    def _wait(self, path, timeout, poll, on_progress):
        deadline = time.monotonic() + timeout
        while True:
            _, headers, payload = self.request("GET", path)
            job = json.loads(payload.decode("utf-8"))
            if on_progress is not None:
                on_progress(job)
            if job.get("status") in FINISHED:
                return job
            delay = _retry_after_seconds(headers)
            delay = poll if delay is None else delay
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError("{} still {} after {} s".format(
                    path, job.get("status"), timeout))
            self._sleep(min(delay, remaining))

    def result(self, job_id):
        return self._json("GET", self._job_path(job_id) + "/result")

    def result_bytes(self, job_id, form="json"):
        """The job result in one of RESULT_MEDIA_TYPES ("json", "csv", "npz"), as bytes."""
        _, _, payload = self.request("GET", self._job_path(job_id) + "/result",
                                     accept=RESULT_MEDIA_TYPES[form])
        return payload

    def result_arrays(self, job_id):
        """The job's time histories as NumPy arrays (t, blade, h, alpha_deg, lift, moment;
        per-blade arrays are blades x samples), from the .npz form. Needs numpy."""
        import numpy  # only this method needs it
        with numpy.load(io.BytesIO(self.result_bytes(job_id, "npz"))) as archive:
            return {name: archive[name] for name in archive.files}

    def plot(self, job_id, forces=False):
        """The job's time histories as SVG text; with `forces`, lift and moment too."""
        path = self._job_path(job_id) + "/plot.svg" + ("?forces=true" if forces else "")
        _, _, payload = self.request("GET", path)
        return payload.decode("utf-8")

    def cancel(self, job_id):
        return self._json("DELETE", self._job_path(job_id))

    # Mistuning sweeps: the request of `indicial sweep`, run as a job that survives restarts.
    def submit_sweep(self, request):
        return self._json("POST", "/v1/sweeps", request)

    def sweep(self, sweep_id):
        """The sweep resource: samples_done of samples, and the statistics so far."""
        return self._json("GET", self._sweep_path(sweep_id))

    def list_sweeps(self, cursor=None, limit=None):
        return self._json("GET", "/v1/sweeps", query={"cursor": cursor, "limit": limit})

    def wait_sweep(self, sweep_id, timeout=3600.0, poll=0.5, on_progress=None):
        """Polls until the sweep has finished, as wait() does for a job; returns the sweep."""
        return self._wait(self._sweep_path(sweep_id), timeout, poll, on_progress)

    def sweep_result(self, sweep_id):
        """The statistics of every sample of a succeeded sweep."""
        return self._json("GET", self._sweep_path(sweep_id) + "/result")

    def cancel_sweep(self, sweep_id):
        """Cancels a queued or running sweep; the statistics of its samples done are kept."""
        return self._json("DELETE", self._sweep_path(sweep_id))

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

    @staticmethod
    def _sweep_path(sweep_id):
        return "/v1/sweeps/" + urllib.parse.quote(sweep_id, safe="")


def build_parser():
    parser = argparse.ArgumentParser(prog="indicial-client",
                                     description="Client for the indicial service.")
    parser.add_argument("--url", default=None,
                        help="service URL (default $INDICIAL_URL or {})".format(DEFAULT_URL))
    parser.add_argument("--timeout", type=float, default=600.0,
                        help="seconds to wait for a job with --wait (default 600)")
    parser.add_argument("--pretty", action="store_true", help="indent the JSON printed")
    commands = parser.add_subparsers(dest="command", required=True)
    march = commands.add_parser("march", help="submit a time-marching job")
    march.add_argument("request", help="job request JSON file, - for stdin")
    march.add_argument("--wait", action="store_true",
                       help="wait for the job and print its result instead of the job")
    for name, what in (("coefficients", "frequency-domain coefficients"),
                       ("fit", "fitted indicial functions"),
                       ("stability", "aeroelastic eigenvalues"),
                       ("flutter", "flutter and divergence speeds over a velocity sweep"),
                       ("forced-response", "steady response to engine-order forcing over a sweep"),
                       ("forces", "forces for prescribed motion")):
        command = commands.add_parser(name, help=what)
        command.add_argument("request", help="request JSON file, - for stdin")
    for name, what in (("job", "status of a job"), ("cancel", "cancel a queued or running job")):
        commands.add_parser(name, help=what).add_argument("id", help="job id")
    result = commands.add_parser("result", help="result of a succeeded job")
    result.add_argument("id", help="job id")
    result.add_argument("--format", choices=sorted(RESULT_MEDIA_TYPES), default="json",
                        help="json (default), csv (a table of the histories) or npz (NumPy)")
    result.add_argument("-o", "--output", help="write to this file instead of stdout")
    plot = commands.add_parser("plot", help="save the SVG picture of a job's histories")
    plot.add_argument("id", help="job id")
    plot.add_argument("-o", "--output", required=True, help="the .svg file to write")
    plot.add_argument("--forces", action="store_true", help="draw lift and moment too")
    for name, what in (("jobs", "list jobs (newest first)"), ("fits", "list stored fits")):
        listing = commands.add_parser(name, help=what)
        listing.add_argument("--limit", type=int, default=None, help="at most this many (1-100)")
        listing.add_argument("--cursor", default=None, help="the next_cursor of a previous page")
    commands.add_parser("health", help="liveness and database")
    commands.add_parser("limits", help="configured limits")
    return parser


def read_request(path, stdin=None):
    if path == "-":
        return json.load(stdin or sys.stdin)
    with open(path, encoding="utf-8") as handle:
        return json.load(handle)


class ProgressLine:
    """Draws "job ID running marching 42% ETA 12s" on one line of a terminal, rewritten at every
    poll."""

    def __init__(self, stream):
        self.stream = stream
        self.drawn = False

    def __call__(self, job):
        if not self.stream.isatty():
            return
        line = "job {} {}".format(job.get("id"), job.get("status"))
        if job.get("phase"):
            line += " " + job["phase"]
        line += " {:3.0f}%".format(100.0 * (job.get("progress") or 0.0))
        if job.get("eta_seconds") is not None:
            line += " ETA {:.0f}s".format(job["eta_seconds"])
        self.stream.write("\r\033[K" + line)
        self.stream.flush()
        self.drawn = True

    def close(self):
        if self.drawn:
            self.stream.write("\n")
            self.stream.flush()


def write_output(payload, path):
    """Writes bytes to `path`, or to stdout when there is no path."""
    if path:
        with open(path, "wb") as handle:
            handle.write(payload)
        return
    sys.stdout.flush()
    sys.stdout.buffer.write(payload)
    sys.stdout.buffer.flush()


def run(args, client):
    """Executes a parsed command line; returns the document to print (None: nothing to print)."""
    command = args.command
    if command == "march":
        job = client.submit_job(read_request(args.request))
        if not args.wait:
            return job
        progress = ProgressLine(sys.stderr)
        try:
            job = client.wait(job["id"], timeout=args.timeout, on_progress=progress)
        finally:
            progress.close()
        if job["status"] != "succeeded":
            raise JobFailedError(job)
        return client.result(job["id"])
    if command in ("coefficients", "fit", "stability", "flutter", "forced-response", "forces"):
        return getattr(client, command.replace("-", "_"))(read_request(args.request))
    if command == "result":
        if args.format == "npz" and not args.output and sys.stdout.isatty():
            raise ValueError("the npz form is binary: write it to a file with -o FILE")
        if args.format == "json" and not args.output:
            return client.result(args.id)
        write_output(client.result_bytes(args.id, args.format), args.output)
        return None
    if command == "plot":
        write_output(client.plot(args.id, forces=args.forces).encode("utf-8"), args.output)
        return None
    if command in ("job", "cancel"):
        return getattr(client, command)(args.id)
    if command in ("jobs", "fits"):
        listing = client.list_jobs if command == "jobs" else client.list_fits
        return listing(cursor=args.cursor, limit=args.limit)
    return {"health": client.health, "limits": client.limits}[command]()


def print_document(document, pretty):
    if pretty:
        json.dump(document, sys.stdout, indent=2)
    else:
        json.dump(document, sys.stdout, separators=(",", ":"))
    sys.stdout.write("\n")
    sys.stdout.flush()


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        document = run(args, Client(args.url))
        if document is not None:
            print_document(document, args.pretty)
    except BrokenPipeError:
        # The reader went away (| head): say nothing, and keep Python's flush at exit quiet.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    except ProblemError as error:
        print(error, file=sys.stderr)
        return 1
    except (JobFailedError, OSError, ValueError) as error:
        print("indicial-client: {}".format(error), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
