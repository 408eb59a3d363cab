"""Tests of the Python client (standard library unittest).

The offline tests always run: argument parsing, problem formatting, and the HTTP plumbing
against a stub server on the loopback interface. The service tests run against a live
service when INDICIAL_URL is set (e.g. INDICIAL_URL=http://127.0.0.1:8080) and are skipped
otherwise.

    python3 -m unittest discover -s clients/python -v
"""

import io
import json
import os
import pathlib
import threading
import unittest
from contextlib import redirect_stderr, redirect_stdout
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import indicial_client
from indicial_client import Client, ProblemError

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"
SERVICE_URL = os.environ.get("INDICIAL_URL")


def example(name):
    return json.loads((EXAMPLES / name).read_text())


class ArgumentParsingTest(unittest.TestCase):
    def test_march_with_wait_and_url(self):
        args = indicial_client.build_parser().parse_args(
            ["--url", "http://example.test:1", "march", "job.json", "--wait"])
        self.assertEqual(args.command, "march")
        self.assertEqual(args.request, "job.json")
        self.assertTrue(args.wait)
        self.assertEqual(args.url, "http://example.test:1")

    def test_march_without_wait_submits_only(self):
        args = indicial_client.build_parser().parse_args(["march", "-"])
        self.assertFalse(args.wait)
        self.assertIsNone(args.url)

    def test_every_request_command_takes_a_file(self):
        for command in ("coefficients", "fit", "stability", "forces"):
            args = indicial_client.build_parser().parse_args([command, "req.json"])
            self.assertEqual((args.command, args.request), (command, "req.json"))

    def test_a_command_is_required(self):
        with redirect_stderr(io.StringIO()), self.assertRaises(SystemExit):
            indicial_client.build_parser().parse_args([])

    def test_requests_are_read_from_stdin_with_a_dash(self):
        self.assertEqual(indicial_client.read_request("-", io.StringIO('{"blades": 4}')),
                         {"blades": 4})


class ProblemErrorTest(unittest.TestCase):
    def test_lists_every_offending_field(self):
        error = ProblemError(422, {
            "type": "about:blank", "title": "Invalid request", "status": 422,
            "detail": "/cascade/pitch_chord_ratio: must be > 0",
            "errors": [{"pointer": "/cascade/pitch_chord_ratio", "message": "must be > 0"},
                       {"pointer": "", "message": "missing required field 'flow'"}]})
        self.assertEqual(str(error), "422 Invalid request\n"
                                     "  /cascade/pitch_chord_ratio: must be > 0\n"
                                     "  (body): missing required field 'flow'")
        self.assertEqual(error.problem["errors"][0]["pointer"], "/cascade/pitch_chord_ratio")

    def test_shows_the_detail_when_no_field_is_named(self):
        error = ProblemError(404, {"title": "Not found", "status": 404, "detail": "no job x"})
        self.assertEqual(str(error), "404 Not found\n  no job x")

    def test_a_body_that_is_not_a_problem_document_becomes_one(self):
        problem = indicial_client._problem_from(502, "Bad Gateway", "text/html", b"<h1>down</h1>")
        self.assertEqual(problem["status"], 502)
        self.assertEqual(problem["title"], "Bad Gateway")
        self.assertEqual(problem["detail"], "<h1>down</h1>")


class ClientUrlTest(unittest.TestCase):
    def test_joins_paths_and_drops_unset_query_parameters(self):
        client = Client("http://127.0.0.1:8080/")
        self.assertEqual(client.url("/v1/jobs", {"cursor": None, "limit": 5}),
                         "http://127.0.0.1:8080/v1/jobs?limit=5")
        self.assertEqual(client.url("/v1/health"), "http://127.0.0.1:8080/v1/health")


class StubService(BaseHTTPRequestHandler):
    """Answers like the service: a job that runs for two polls, then succeeds."""

    polls = 0

    def log_message(self, *args):
        pass

    def send(self, status, document, content_type="application/json", headers=()):
        body = json.dumps(document).encode()
        self.send_response(status)
        self.send_header("Content-Type", content_type)
        self.send_header("Content-Length", str(len(body)))
        for name, value in headers:
            self.send_header(name, value)
        self.end_headers()
        self.wfile.write(body)

    def job(self, status):
        return {"id": "j1", "status": status, "progress": 1.0 if status == "succeeded" else 0.5,
                "created": "2024-05-01T12:00:00Z", "started": None, "finished": None,
                "error": None, "links": {"self": "/v1/jobs/j1", "result": "/v1/jobs/j1/result",
                                         "plot": "/v1/jobs/j1/plot.svg"}}

    def do_POST(self):
        request = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        if self.path == "/v1/jobs" and "blades" in request:
            self.send(202, self.job("queued"), headers=[("Location", "/v1/jobs/j1")])
        else:
            self.send(422, {"type": "about:blank", "title": "Invalid request", "status": 422,
                            "errors": [{"pointer": "", "message": "missing required field "
                                                                  "'blades'"}]},
                      "application/problem+json")

    def do_GET(self):
        if self.path == "/v1/jobs/j1":
            StubService.polls += 1
            done = StubService.polls > 2
            self.send(200, self.job("succeeded" if done else "running"),
                      headers=[] if done else [("Retry-After", "3")])
        elif self.path == "/v1/jobs/j1/result":
            self.send(200, {"t": [0.0], "blades": [], "summary": {"blades": []},
                            "timing": {"march_seconds": 0.0, "steps": 1}})
        else:
            self.send(404, {"type": "about:blank", "title": "Not found", "status": 404},
                      "application/problem+json")


class StubServiceTest(unittest.TestCase):
    def setUp(self):
        StubService.polls = 0
        self.server = ThreadingHTTPServer(("127.0.0.1", 0), StubService)
        self.thread = threading.Thread(target=self.server.serve_forever, args=(0.05,),
                                       daemon=True)
        self.thread.start()
        self.url = "http://127.0.0.1:{}".format(self.server.server_address[1])
        self.sleeps = []
        self.client = Client(self.url, timeout=5, sleep=self.sleeps.append)

    def tearDown(self):
        self.server.shutdown()
        self.server.server_close()
        self.thread.join()

    def test_wait_polls_as_often_as_retry_after_says(self):
        job = self.client.submit_job({"blades": 4})
        finished = self.client.wait(job["id"], timeout=60)
        self.assertEqual(finished["status"], "succeeded")
        self.assertEqual(self.sleeps, [3.0, 3.0])

    def test_wait_gives_up_at_the_timeout(self):
        with self.assertRaises(TimeoutError):
            self.client.wait("j1", timeout=0)

    def test_rejected_requests_raise_with_the_problem_document(self):
        with self.assertRaises(ProblemError) as caught:
            self.client.submit_job({})
        self.assertEqual(caught.exception.status, 422)
        self.assertEqual(caught.exception.problem["errors"][0]["pointer"], "")
        with self.assertRaises(ProblemError) as caught:
            self.client.job("missing")
        self.assertEqual(caught.exception.status, 404)

    def test_march_with_wait_prints_the_result(self):
        StubService.polls = 2  # the job is done at the first poll: no real sleeping
        out, err = io.StringIO(), io.StringIO()
        request = EXAMPLES / "damping_bending_ibpa0.json"
        with redirect_stdout(out), redirect_stderr(err):
            status = indicial_client.main(["--url", self.url, "--timeout", "30", "march",
                                           str(request), "--wait"])
        self.assertEqual(status, 0, err.getvalue())
        self.assertEqual(json.loads(out.getvalue())["timing"]["steps"], 1)

    def test_a_rejected_command_prints_the_problem_and_fails(self):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            status = indicial_client.main(["--url", self.url, "coefficients",
                                           str(EXAMPLES / "coefficients_reference.json")])
        self.assertEqual(status, 1)
        self.assertIn("422 Invalid request", err.getvalue())
        self.assertEqual(out.getvalue(), "")


@unittest.skipUnless(SERVICE_URL, "INDICIAL_URL is not set: no service to test against")
class ServiceTest(unittest.TestCase):
    """Runs the shipped examples against a live service."""

    def setUp(self):
        self.client = Client(SERVICE_URL, timeout=120)

    def test_health_and_limits(self):
        self.assertIn(self.client.health()["status"], ("ok", "degraded"))
        self.assertGreaterEqual(self.client.limits()["max_blades"], 4)

    def test_reference_coefficients_have_a_row_per_ibpa_and_frequency(self):
        response = self.client.coefficients(example("coefficients_reference.json"))
        self.assertEqual(len(response["rows"]), 4 * 101)
        self.assertEqual(response["cascade"]["elastic_axis"], 0.5)

    def test_a_repeated_fit_is_served_from_the_cache(self):
        first = self.client.fit(example("fit_reference.json"))
        second = self.client.fit(example("fit_reference.json"))
        self.assertEqual(first["id"], second["id"])
        self.assertEqual(second["cache"], "hit")
        self.assertEqual(self.client.get_fit(first["id"])["id"], first["id"])
        self.assertIn("items", self.client.list_fits(limit=5))

    def test_an_invalid_request_names_the_offending_field(self):
        request = example("coefficients_reference.json")
        request["cascade"]["pitch_chord_ratio"] = 0
        with self.assertRaises(ProblemError) as caught:
            self.client.coefficients(request)
        self.assertEqual(caught.exception.status, 422)
        pointers = [e["pointer"] for e in caught.exception.problem["errors"]]
        self.assertIn("/cascade/pitch_chord_ratio", pointers)

    def test_a_damping_job_runs_to_a_result_for_every_blade(self):
        job = self.client.submit_job(example("damping_bending_ibpa0.json"))
        finished = self.client.wait(job["id"], timeout=300)
        self.assertEqual(finished["status"], "succeeded", finished.get("error"))
        result = self.client.result(job["id"])
        self.assertEqual(len(result["blades"]), 4)
        self.assertEqual(len(result["t"]), len(result["blades"][0]["h"]))

    def test_stability_and_forces(self):
        stability = self.client.stability(example("stability_reference.json"))
        self.assertEqual(len(stability["tuned"]), 4)
        forces = self.client.forces(example("forces_harmonic.json"))
        self.assertEqual(len(forces["blades"]), 4)
        self.assertEqual(len(forces["t"]), 200)

    def test_an_unknown_job_is_not_found(self):
        with self.assertRaises(ProblemError) as caught:
            self.client.job("no-such-job")
        self.assertEqual(caught.exception.status, 404)


if __name__ == "__main__":
    unittest.main()
