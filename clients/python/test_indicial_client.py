"""Tests of the Python client (standard library unittest).

The offline tests always run: argument parsing, problem formatting, and the HTTP plumbing
against a stub server on the loopback interface. The service tests run against a live
service when INDICIAL_URL is set (e.g. INDICIAL_URL=http://127.0.0.1:8080) and are skipped
otherwise.

    python3 -m unittest discover -s clients/python -v
"""

import array
import ast
import io
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import threading
import unittest
import zipfile
from contextlib import redirect_stderr, redirect_stdout
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from unittest import mock

import indicial_client
from indicial_client import Client, ProblemError

HERE = pathlib.Path(__file__).resolve().parent
EXAMPLES = HERE.parent / "examples"
SERVICE_URL = os.environ.get("INDICIAL_URL")
try:
    import numpy
except ImportError:
    numpy = None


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
        commands = ("coefficients", "fit", "stability", "flutter", "forced-response", "forces")
        for command in commands:
            args = indicial_client.build_parser().parse_args([command, "req.json"])
            self.assertEqual((args.command, args.request), (command, "req.json"))

    def test_a_command_is_required(self):
        with redirect_stderr(io.StringIO()), self.assertRaises(SystemExit):
            indicial_client.build_parser().parse_args([])

    def test_listings_take_a_limit_and_a_cursor(self):
        args = indicial_client.build_parser().parse_args(["jobs", "--limit", "3"])
        self.assertEqual((args.command, args.limit, args.cursor), ("jobs", 3, None))
        args = indicial_client.build_parser().parse_args(["fits", "--cursor", "c1"])
        self.assertEqual((args.limit, args.cursor), (None, "c1"))

    def test_result_takes_a_format_and_an_output_file(self):
        args = indicial_client.build_parser().parse_args(
            ["result", "j1", "--format", "npz", "-o", "r.npz"])
        self.assertEqual((args.id, args.format, args.output), ("j1", "npz", "r.npz"))
        self.assertEqual(indicial_client.build_parser().parse_args(["result", "j1"]).format,
                         "json")
        with redirect_stderr(io.StringIO()), self.assertRaises(SystemExit):
            indicial_client.build_parser().parse_args(["result", "j1", "--format", "png"])

    def test_plot_needs_an_output_file(self):
        args = indicial_client.build_parser().parse_args(["plot", "j1", "-o", "p.svg"])
        self.assertEqual((args.id, args.output), ("j1", "p.svg"))
        with redirect_stderr(io.StringIO()), self.assertRaises(SystemExit):
            indicial_client.build_parser().parse_args(["plot", "j1"])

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

    def send_raw(self, status, body, content_type):
        self.send_response(status)
        self.send_header("Content-Type", content_type)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def job(self, status):
        running = status == "running"
        return {"id": "j1", "status": status, "progress": 1.0 if status == "succeeded" else 0.5,
                "phase": "marching" if running else None, "eta_seconds": 12.3 if running else None,
                "created": "2024-05-01T12:00:00Z", "started": None, "finished": None,
                "error": None, "links": {"self": "/v1/jobs/j1", "result": "/v1/jobs/j1/result",
                                         "plot": "/v1/jobs/j1/plot.svg"}}

    def sweep(self, status):
        sweep = self.job(status)
        sweep.update({"samples": 40, "samples_done": 40 if status == "succeeded" else 10,
                      "statistics": None,
                      "links": {"self": "/v1/sweeps/s1", "result": "/v1/sweeps/s1/result"}})
        sweep["id"] = "s1"
        return sweep

    def do_POST(self):
        request = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        if self.path == "/v1/sweeps" and "distribution" in request:
            self.send(202, self.sweep("queued"), headers=[("Location", "/v1/sweeps/s1")])
        elif self.path == "/v1/jobs" and "blades" in request:
            self.send(202, self.job("queued"), headers=[("Location", "/v1/jobs/j1")])
        else:
            self.send(422, {"type": "about:blank", "title": "Invalid request", "status": 422,
                            "errors": [{"pointer": "", "message": "missing required field "
                                                                  "'blades'"}]},
                      "application/problem+json")

    def do_GET(self):
        if self.path == "/v1/sweeps/s1":
            StubService.polls += 1
            done = StubService.polls > 1
            self.send(200, self.sweep("succeeded" if done else "running"),
                      headers=[] if done else [("Retry-After", "2")])
        elif self.path == "/v1/sweeps/s1/result":
            self.send(200, {"samples": 40})
        elif self.path == "/v1/jobs/j1":
            StubService.polls += 1
            done = StubService.polls > 2
            self.send(200, self.job("succeeded" if done else "running"),
                      headers=[] if done else [("Retry-After", "3")])
        elif self.path == "/v1/jobs/j1/result" and self.headers["Accept"] == "text/csv":
            self.send_raw(200, b"t_s,h_0_m\r\n0.0,0.002\r\n", "text/csv")
        elif self.path == "/v1/jobs/j1/result":
            self.send(200, {"t": [0.0], "blades": [], "summary": {"blades": []},
                            "timing": {"march_seconds": 0.0, "steps": 1}})
        elif self.path == "/v1/jobs/j1/plot.svg":
            self.send_raw(200, b"<svg/>", "image/svg+xml")
        elif self.path == "/v1/whoami":
            self.send(200, {"authorization": self.headers["Authorization"]})
        elif self.path == "/v1/jobs/j1/plot.svg?forces=true":
            self.send_raw(200, b"<svg><!-- forces --></svg>", "image/svg+xml")
        elif self.path.split("?")[0] == "/v1/jobs":
            self.send(200, {"items": [self.job("succeeded")] * 3, "next_cursor": self.path})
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

    def test_a_sweep_is_submitted_waited_for_and_its_statistics_read(self):
        sweep = self.client.submit_sweep({"distribution": {"samples": 40}})
        seen = []
        finished = self.client.wait_sweep(sweep["id"], timeout=60, on_progress=seen.append)
        self.assertEqual(finished["status"], "succeeded")
        self.assertEqual([s["samples_done"] for s in seen], [10, 40])
        self.assertEqual(self.sleeps, [2.0])
        self.assertEqual(self.client.sweep_result("s1"), {"samples": 40})

    def test_the_token_is_sent_as_bearer_only_when_set(self):
        def sent(**token):
            client = Client(self.url, timeout=5, **token)
            return json.loads(client.request("GET", "/v1/whoami")[2])["authorization"]
        with mock.patch.dict(os.environ, {"INDICIAL_TOKEN": ""}):
            self.assertIsNone(sent())
            self.assertEqual(sent(token="s3cret"), "Bearer s3cret")
        with mock.patch.dict(os.environ, {"INDICIAL_TOKEN": "from-env"}):
            self.assertEqual(sent(), "Bearer from-env")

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

    def run_main(self, *argv):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            status = indicial_client.main(["--url", self.url] + list(argv))
        return status, out.getvalue(), err.getvalue()

    def test_documents_are_printed_compact_unless_pretty(self):
        status, out, _ = self.run_main("jobs", "--limit", "3")
        self.assertEqual(status, 0)
        self.assertEqual(out.count("\n"), 1)
        self.assertEqual(json.loads(out)["next_cursor"], "/v1/jobs?limit=3")
        _, pretty, _ = self.run_main("--pretty", "jobs")
        self.assertGreater(pretty.count("\n"), 10)

    def test_result_and_plot_are_written_to_files(self):
        with tempfile.TemporaryDirectory() as folder:
            csv_path = os.path.join(folder, "r.csv")
            svg_path = os.path.join(folder, "p.svg")
            self.assertEqual(self.run_main("result", "j1", "--format", "csv", "-o", csv_path),
                             (0, "", ""))
            self.assertEqual(self.run_main("plot", "j1", "-o", svg_path), (0, "", ""))
            self.assertEqual(pathlib.Path(svg_path).read_text(), "<svg/>")
            self.assertEqual(self.run_main("plot", "j1", "--forces", "-o", svg_path), (0, "", ""))
            self.assertEqual(pathlib.Path(svg_path).read_text(), "<svg><!-- forces --></svg>")
            self.assertEqual(self.run_main("plot", "j1", "-o", svg_path), (0, "", ""))
            self.assertEqual(pathlib.Path(csv_path).read_bytes(), b"t_s,h_0_m\r\n0.0,0.002\r\n")
            self.assertEqual(pathlib.Path(svg_path).read_text(), "<svg/>")

    def test_the_progress_line_is_drawn_on_a_terminal_only(self):
        class Terminal(io.StringIO):
            def isatty(self):
                return True

        terminal, log = Terminal(), io.StringIO()
        for stream in (terminal, log):
            StubService.polls = 0
            line = indicial_client.ProgressLine(stream)
            self.client.wait("j1", timeout=60, on_progress=line)
            line.close()
        self.assertIn("\r\033[Kjob j1 running marching  50% ETA 12s", terminal.getvalue())
        self.assertTrue(terminal.getvalue().endswith("job j1 succeeded 100%\n"))
        self.assertEqual(log.getvalue(), "")

    def test_a_closed_pipe_ends_the_command_quietly(self):
        command = [sys.executable, str(HERE / "indicial_client.py"), "--url", self.url,
                   "--pretty", "jobs"]
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        process.stdout.close()  # the reader is gone before the command writes
        error = process.stderr.read().decode()
        process.stderr.close()
        self.assertEqual(process.wait(timeout=30), indicial_client.EXIT_BROKEN_PIPE)
        self.assertEqual(error, "")

    def test_a_rejected_command_prints_the_problem_and_fails(self):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            status = indicial_client.main(["--url", self.url, "coefficients",
                                           str(EXAMPLES / "coefficients_reference.json")])
        self.assertEqual(status, 1)
        self.assertIn("422 Invalid request", err.getvalue())
        self.assertEqual(out.getvalue(), "")


def npz_arrays(payload):
    """{name: (descr, shape, values)} of an .npz, read with zipfile and the .npy layout (format
    1.0: magic, version, header length, a Python dict literal, the values), without numpy."""
    arrays = {}
    with zipfile.ZipFile(io.BytesIO(payload)) as archive:
        for name in archive.namelist():
            data = archive.read(name)
            assert data[:8] == b"\x93NUMPY\x01\x00", name
            length = int.from_bytes(data[8:10], "little")
            header = ast.literal_eval(data[10:10 + length].decode("latin1"))
            assert not header["fortran_order"]
            values = array.array("d" if header["descr"] == "<f8" else "q")
            values.frombytes(data[10 + length:])
            if sys.byteorder != "little":
                values.byteswap()
            arrays[name[:-len(".npy")]] = (header["descr"], list(header["shape"]),
                                           values.tolist())
    return arrays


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

    def test_a_sweep_runs_to_the_statistics_of_its_samples(self):
        request = example("sweeps/mistuning_sweep.json")
        sweep = self.client.wait_sweep(self.client.submit_sweep(request)["id"], timeout=600)
        self.assertEqual(sweep["status"], "succeeded", sweep.get("error"))
        self.assertEqual(sweep["samples_done"], 40)
        statistics = self.client.sweep_result(sweep["id"])
        self.assertEqual(statistics["samples"], 40)
        self.assertIn("whitehead_bound", statistics["magnification"])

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

    def test_a_result_is_the_same_numbers_in_json_csv_and_npz(self):
        job = self.client.submit_job(example("damping_torsion_ibpa180.json"))
        self.assertEqual(self.client.wait(job["id"], timeout=300)["status"], "succeeded")
        result = self.client.result(job["id"])
        rows = self.client.result_bytes(job["id"], "csv").decode("ascii").splitlines()
        names = rows[0].split(",")
        columns = dict(zip(names, zip(*[[float(x) for x in row.split(",")] for row in rows[1:]])))
        self.assertEqual(list(columns["t_s"]), result["t"])
        arrays = npz_arrays(self.client.result_bytes(job["id"], "npz"))
        self.assertEqual(arrays["t"][1], [len(result["t"])])
        self.assertEqual(arrays["t"][2], result["t"])
        samples = len(result["t"])
        for field, column, unit in (("h", "h", "m"), ("alpha_deg", "alpha", "deg"),
                                    ("lift", "lift", "N_per_m"), ("moment", "moment", "N")):
            descr, shape, values = arrays[field]
            self.assertEqual((descr, shape), ("<f8", [len(result["blades"]), samples]))
            for row, blade in enumerate(result["blades"]):
                name = "{}_{}_{}".format(column, blade["blade"], unit)
                self.assertEqual(list(columns[name]), blade[field], name)
                self.assertEqual(values[row * samples:(row + 1) * samples], blade[field], name)

    @unittest.skipUnless(numpy, "numpy is not installed")
    def test_numpy_loads_the_npz_form(self):
        job = self.client.submit_job(example("damping_bending_ibpa0.json"))
        self.assertEqual(self.client.wait(job["id"], timeout=300)["status"], "succeeded")
        result = self.client.result(job["id"])
        arrays = self.client.result_arrays(job["id"])
        self.assertEqual(arrays["h"].shape, (len(result["blades"]), len(result["t"])))
        self.assertEqual(arrays["t"].tolist(), result["t"])
        self.assertEqual(arrays["alpha_deg"][2].tolist(), result["blades"][2]["alpha_deg"])
        self.assertEqual(arrays["blade"].tolist(), [b["blade"] for b in result["blades"]])

    def test_a_form_the_service_does_not_offer_is_406(self):
        job = self.client.submit_job(example("damping_bending_ibpa0.json"))
        self.client.wait(job["id"], timeout=300)
        with self.assertRaises(ProblemError) as caught:
            self.client.request("GET", "/v1/jobs/{}/result".format(job["id"]), accept="image/png")
        self.assertEqual(caught.exception.status, 406)
        self.assertIn("text/csv", caught.exception.problem["offered"])

    def test_the_command_line_saves_plots_and_lists_with_a_limit(self):
        job = self.client.submit_job(example("damping_bending_ibpa0.json"))
        self.client.wait(job["id"], timeout=300)
        with tempfile.TemporaryDirectory() as folder:
            svg = os.path.join(folder, "plot.svg")
            out = io.StringIO()
            with redirect_stdout(out):
                self.assertEqual(indicial_client.main(["--url", SERVICE_URL, "plot", job["id"],
                                                       "-o", svg]), 0)
                self.assertEqual(indicial_client.main(["--url", SERVICE_URL, "jobs", "--limit",
                                                       "1"]), 0)
            self.assertTrue(pathlib.Path(svg).read_text().lstrip().startswith("<"))
            self.assertIn("<svg", pathlib.Path(svg).read_text())
            self.assertEqual(len(json.loads(out.getvalue())["items"]), 1)

    def test_stability_and_forces(self):
        stability = self.client.stability(example("stability_reference.json"))
        self.assertEqual(len(stability["tuned"]), 4)
        forces = self.client.forces(example("forces_harmonic.json"))
        self.assertEqual(len(forces["blades"]), 4)
        self.assertEqual(len(forces["t"]), 200)

    def test_flutter_sweep(self):
        request = example("flutter_reference.json")
        sweep = self.client.flutter(request)
        self.assertEqual(len(sweep["velocity"]), request["velocity"]["points"])
        flutter = sweep["flutter"]
        # The flutter point lies inside the sweep, where the critical mode's damping is ~0.
        self.assertLess(request["velocity"]["from"], flutter["velocity"])
        self.assertLess(flutter["velocity"], request["velocity"]["to"])
        self.assertLess(abs(flutter["damping_ratio"]), 1e-6)

    def test_forced_response_sweep(self):
        request = example("forced_response_sweep.json")
        response = self.client.forced_response(request)
        self.assertEqual(len(response["frequency_hz"]), request["frequency"]["points"])
        self.assertEqual(len(response["blades"]), request["blades"])
        # Mistuning magnifies the largest blade's peak over the tuned rotor's.
        self.assertGreater(response["magnification"]["h"], 1.0)

    def test_an_unknown_job_is_not_found(self):
        with self.assertRaises(ProblemError) as caught:
            self.client.job("no-such-job")
        self.assertEqual(caught.exception.status, 404)


if __name__ == "__main__":
    unittest.main()
