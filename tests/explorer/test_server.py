"""The explorer's server at its edges (issue 31): the websocket's allowed origins on a
non-loopback ``--host`` (item 2), Ctrl-C exits 130 with one line (item 17), one G process per
session, a page's text escaped, and an upload's bounds in the browser and on the server.

The server runs for real (``dubins-defense explore`` in its own session); the websocket
handshake is written by hand, so that the test sends the ``Origin`` a foreign web page
would send.
"""

from __future__ import annotations

import html
import os
import socket
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from testkit.cli import sigint_default
from testkit.processes import interrupt_group
from testkit.waiting import wait_until

pytest.importorskip("panel", reason="the explore extra (panel) is not installed")

from explorer import server, text  # noqa: E402  (after the skip: explorer needs panel)
from explorer.upload import decode_upload  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Explore:
    """``dubins-defense explore --no-browser`` in its own session; stderr collected."""

    def __init__(self, *argv: str) -> None:
        self.port = free_port()
        env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "experiments.cli", "explore", "--no-browser", "--port",
             str(self.port), *argv], cwd=ROOT, env=env, stdout=subprocess.PIPE,
            stderr=subprocess.PIPE, text=True, start_new_session=True,
            preexec_fn=sigint_default)
        self.lines: list[str] = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.proc.stderr:
            self.lines.append(line.rstrip("\n"))

    def listening(self) -> None:
        wait_until(lambda: any("serving http" in x for x in self.lines), "the server",
                   while_alive=lambda: self.proc.poll() is None)

        def accepts() -> bool:
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=2):
                    return True
            except OSError:
                return False

        wait_until(accepts, "the port", while_alive=lambda: self.proc.poll() is None)

    def handshake(self, origin: str) -> str:
        """The status line of a websocket upgrade to /ws sent with ``Origin: origin``."""
        request = (f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{self.port}\r\nUpgrade: websocket\r\n"
                   "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                   f"Sec-WebSocket-Version: 13\r\nOrigin: {origin}\r\n\r\n")
        with socket.create_connection(("127.0.0.1", self.port), timeout=30) as s:
            s.sendall(request.encode())
            return s.recv(4096).decode(errors="replace").split("\r\n")[0]

    def stop(self) -> tuple[int, list[str]]:
        """Ctrl-C to the group; (exit status, stderr lines after it)."""
        seen = len(self.lines)
        return interrupt_group(self.proc), self.lines[seen:]


@pytest.mark.slow
def test_a_foreign_origin_is_refused_on_a_non_loopback_host_and_ctrl_c_exits_130():
    """Item 2: with --host 0.0.0.0 a handshake from http://evil.example got 101 (any page a
    user visits could drive the explorer); item 17: Ctrl-C exited 0."""
    run = Explore("--host", "0.0.0.0")
    try:
        run.listening()
        warning = next(x for x in run.lines if "binding 0.0.0.0" in x)
        assert f"0.0.0.0:{run.port}" in warning and "--allow-origin" in warning
        status = run.handshake("http://evil.example")
        assert " 101 " not in status + " " and "403" in status, status
    finally:
        rc, after = run.stop()
    assert rc == 130, (rc, after)
    assert after[-1:] == ["dubins-defense: interrupted: the explorer stopped; nothing was "
                          "written"], after


def test_allowed_origins_never_any():
    assert server.allowed_origins("127.0.0.1", 5006) == [
        "127.0.0.1:5006", "localhost:5006"]
    assert server.allowed_origins("0.0.0.0", 5006) == ["0.0.0.0:5006"]
    assert server.allowed_origins("10.1.2.3", 80, ["lab.example:80"]) == [
        "10.1.2.3:80", "lab.example:80"]
    with pytest.raises(ValueError, match="any web page"):
        server.allowed_origins("0.0.0.0", 5006, ["*"])
    assert server.is_loopback("::1") and server.is_loopback("127.0.0.5")
    assert not server.is_loopback("0.0.0.0") and not server.is_loopback("::")


def test_allow_origin_star_is_refused_by_the_command():
    proc = subprocess.run([sys.executable, "-m", "experiments.cli", "explore", "--no-browser",
                           "--allow-origin", "*"], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        "dubins-defense: error: --allow-origin *: any origin would let any web page drive the "
        "explorer from a visitor's browser; name the hosts"]


PAYLOAD = "<img src=x onerror=alert(1)>"


@pytest.mark.parametrize("line", [
    f"--params: unknown key(s) {PAYLOAD}; allowed: nu",
    f"--params: {PAYLOAD}.toml is not valid TOML",
    "a & b < c > d \" ' </div><script>alert(1)</script>",
])
def test_messages_are_set_as_text(line):
    """Item 1: the upload's error text was rendered as HTML (a key, a value or the file's
    name ran script in the page); it is escaped, so the browser shows it literally."""
    out = text.message_html(line, "error")
    assert "<img" not in out and "<script" not in out
    inner = out[out.index(">") + 1:out.rindex("</div>")]
    assert html.unescape(inner) == line
    assert "<script" not in text.code_html(f"dubins-defense simulate --arrivals {PAYLOAD}")


def test_an_upload_too_large_is_named_without_its_content():
    """Item 6: the browser sends only the name and size of a file past the limit; the server
    checks the size again, whatever the page sends."""
    assert decode_upload([1, "big.toml", 25_000_000, ""]) == ("big.toml", 25_000_000, None)
    big = "A" * (3 * 2**20)  # more base64 than a file within the limit can have
    assert decode_upload([2, "x.toml", 10, big])[2] is None
    assert decode_upload([3, "p.toml", 9, "bnUgPSAwLjcK"]) == ("p.toml", 9, b"nu = 0.7\n")
    assert decode_upload([4, "p.toml", 9, "not base64!"])[2] is None


@pytest.mark.slow
def test_a_closed_page_is_freed():
    """Item 8: the explorer kept about 3.4 MB per page load and never freed it (Panel's
    registry of JavaScript callbacks kept every session's sliders, whose watchers held the
    page; tornado's hour-long idle timer of each request kept its context). A few pages are
    loaded, their sessions end, and no page object stays alive."""
    import gc
    import urllib.request
    import weakref

    import panel as pn

    from explorer import app

    ended: list = []
    real_close = app.Explorer.close

    def close(self, ctx):
        ended.append(weakref.ref(self))
        real_close(self, ctx)

    app.Explorer.close = close
    port = free_port()
    opts = server.server_options("127.0.0.1", port,
                                 server.allowed_origins("127.0.0.1", port))
    srv = pn.serve({"/": app.build_page}, show=False, threaded=True, start=True,
                   unused_session_lifetime_milliseconds=500,
                   check_unused_sessions_milliseconds=250, **opts)
    try:
        wait_until(lambda: _answers(port), "the server")
        for _ in range(3):
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=300) as r:
                assert r.status == 200
        wait_until(lambda: len(ended) >= 3, "the three sessions' end")

        def freed() -> bool:
            gc.collect()
            return all(ref() is None for ref in ended)

        wait_until(freed, "the closed pages freed",
                   timeout=server.IDLE_CONNECTION_TIMEOUT + 120)
    finally:
        app.Explorer.close = real_close
        srv.stop()


def _answers(port: int) -> bool:
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=2):
            return True
    except OSError:
        return False


def test_a_session_runs_at_most_one_g_process():
    """Item 2's limit: a page driven by a script (or a foreign origin, before) could start
    G processes at will; a session starts one, and a second request while it runs starts
    none."""
    import multiprocessing

    from explorer import app

    page = app.Explorer()  # a session's page, outside a server
    try:
        for _ in range(3):
            page.on_demand.start_g()
        g = [c for c in multiprocessing.active_children() if c.name == "explorer-G"]
        assert len(g) == 1
    finally:
        page.on_demand.cancel("test over")
    assert not [c for c in multiprocessing.active_children() if c.name == "explorer-G"]


def test_a_callbacks_exception_is_logged_and_shown_on_its_page(caplog):
    """Issue 32: a server-side failure was silent. Panel's exception handler logs the
    traceback and shows one line on the page of the session that raised it, none on
    another's."""
    import logging

    from bokeh.document import Document
    from panel.io.state import set_curdoc

    from explorer import connection

    class Page:
        def __init__(self):
            self.lines = []

        def show_error(self, line):
            self.lines.append(line)

    mine, other = Page(), Page()
    doc, other_doc = Document(), Document()
    connection.register_page(doc, mine)
    connection.register_page(other_doc, other)
    try:
        raise RuntimeError("boom <b>")
    except RuntimeError as exc:
        with caplog.at_level(logging.ERROR, logger="explorer"), set_curdoc(doc):
            connection.report_exception(exc)
    assert mine.lines == ["dubins-defense: internal error: boom <b> (the traceback is in the "
                          "server's log)"]
    assert other.lines == []
    assert any(r.exc_info and "boom" in str(r.exc_info[1]) for r in caplog.records)


def test_a_busy_port_fails_before_any_work_in_one_line():
    """Issue 32: a busy port printed "serving" and failed about 12 s later. The address is
    bound first: one line on stderr, exit 2, and the kernels were never loaded."""
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        proc = subprocess.run([sys.executable, "-m", "experiments.cli", "explore",
                               "--no-browser", "--port", str(port)], cwd=ROOT,
                              env={**os.environ, "PYTHONPATH": str(ROOT)},
                              capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"dubins-defense: error: --host/--port: cannot listen on "
                               f"127.0.0.1:{port}")


@pytest.mark.slow
def test_port_0_prints_the_port_bound():
    """Issue 32: ``--port 0`` printed http://127.0.0.1:0/, never the port bound."""
    import re

    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
    proc = subprocess.Popen([sys.executable, "-m", "experiments.cli", "explore",
                             "--no-browser", "--port", "0"], cwd=ROOT, env=env,
                            stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=sigint_default)
    lines: list[str] = []
    threading.Thread(target=lambda: lines.extend(line.rstrip() for line in proc.stderr),
                     daemon=True).start()
    try:
        wait_until(lambda: any("serving http" in x for x in lines), "the server",
                   while_alive=lambda: proc.poll() is None)
        port = int(re.search(r"serving http://127\.0\.0\.1:(\d+)/", " ".join(lines))[1])
        assert port != 0
        with socket.create_connection(("127.0.0.1", port), timeout=30):
            pass  # the port printed is the one listening
    finally:
        rc = interrupt_group(proc)
    assert rc == 130
