"""The browser playground (``web/``): serve it on localhost.

``serve()`` finds ``web/`` in the repository checkout this package was built from, builds the
wasm core into it when it is missing (``make wasm``: cargo with the wasm32 target), and serves
it on 127.0.0.1 only. The page is static (ES modules + ``apfplan.wasm``): any static file
server works too, e.g. ``python -m http.server -d web``.

Run it with ``make playground`` or ``python -m apfplan.playground [--port N] [--open]``.
"""

from __future__ import annotations

import functools
import gzip
import http.server
import shutil
import subprocess
import sys
import threading
from pathlib import Path

__all__ = ["find_web_dir", "build", "serve", "make_server"]

WASM = "apfplan.wasm"


class PlaygroundError(RuntimeError):
    """web/ cannot be found or the wasm core cannot be built."""


def find_web_dir() -> Path:
    """``web/`` of the repository checkout (``python/apfplan`` → ``../../web``)."""
    here = Path(__file__).resolve().parent
    web = here.parent.parent / "web"
    if (web / "index.html").is_file():
        return web
    raise PlaygroundError(
        f"the playground's web/ directory is not next to this package ({here}): the apfplan package "
        "is installed outside a repository checkout. Clone the repository and run `make playground` "
        "there (web/ and the wasm build are not part of the Python package)."
    )


def build(web: Path) -> Path:
    """Build the wasm core into ``web/apfplan.wasm`` with ``make wasm`` (when missing)."""
    target = web / WASM
    if target.is_file():
        return target
    root = web.parent
    if shutil.which("make") is None or shutil.which("cargo") is None:
        raise PlaygroundError(f"{target} is missing and make/cargo are not available to build it (run `make wasm` in {root})")
    print(f"building {target} (make wasm) ...", flush=True)
    r = subprocess.run(["make", "-C", str(root), "wasm"])
    if r.returncode != 0 or not target.is_file():
        raise PlaygroundError(f"`make wasm` failed in {root}")
    return target


class _Handler(http.server.SimpleHTTPRequestHandler):
    """Static files with the right types, no caching, and gzip for the .wasm when accepted."""

    extensions_map = {
        **http.server.SimpleHTTPRequestHandler.extensions_map,
        ".wasm": "application/wasm",
        ".js": "text/javascript",
        ".mjs": "text/javascript",
        ".yaml": "text/yaml",
    }
    _gz_cache: dict = {}
    _gz_lock = threading.Lock()

    def end_headers(self) -> None:
        self.send_header("Cache-Control", "no-cache")
        super().end_headers()

    def do_GET(self) -> None:  # noqa: N802 (http.server's name)
        path = Path(self.translate_path(self.path))
        if path.suffix == ".wasm" and path.is_file() and "gzip" in self.headers.get("Accept-Encoding", ""):
            body = self._gzipped(path)
            self.send_response(200)
            self.send_header("Content-Type", "application/wasm")
            self.send_header("Content-Encoding", "gzip")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)
            return
        super().do_GET()

    @classmethod
    def _gzipped(cls, path: Path) -> bytes:
        key = (str(path), path.stat().st_mtime_ns)
        with cls._gz_lock:
            if key not in cls._gz_cache:
                cls._gz_cache = {key: gzip.compress(path.read_bytes(), compresslevel=6)}
            return cls._gz_cache[key]

    def log_message(self, format: str, *args) -> None:  # noqa: A002
        if self.server.verbose:  # type: ignore[attr-defined]
            super().log_message(format, *args)


def make_server(port: int = 8000, web: Path | None = None, verbose: bool = False) -> http.server.ThreadingHTTPServer:
    """An HTTP server for ``web/`` on 127.0.0.1:port (port 0: any free port), not started."""
    web = web or find_web_dir()
    handler = functools.partial(_Handler, directory=str(web))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", port), handler)
    httpd.verbose = verbose  # type: ignore[attr-defined]
    httpd.daemon_threads = True
    wasm = web / WASM
    if wasm.is_file():  # compress it now, not on the first page load
        threading.Thread(target=_Handler._gzipped, args=(wasm,), daemon=True).start()
    return httpd


def serve(port: int = 8000, open_browser: bool = False) -> None:
    """Build the wasm core if needed and serve the playground on http://127.0.0.1:port/."""
    web = find_web_dir()
    build(web)
    httpd = make_server(port, web, verbose=True)
    url = f"http://127.0.0.1:{httpd.server_address[1]}/"
    print(f"apfplan playground: {url}  (serving {web}; Ctrl-C to stop)", flush=True)
    if open_browser:
        import webbrowser

        webbrowser.open(url)
    try:
        httpd.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        httpd.server_close()


def main(argv: list[str] | None = None) -> int:
    """``python -m apfplan.playground``: the same as ``apfplan playground``."""
    from .cli import main as cli_main

    return cli_main(["playground", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
