"""apfplan.playground's server (no browser needed): web/ found, 127.0.0.1 only, the right
types, the .wasm gzipped when accepted, a clear error outside a checkout."""

from __future__ import annotations

import gzip
import threading
import urllib.request
from pathlib import Path

import pytest

from apfplan import playground

WEB = Path(__file__).resolve().parent.parent / "web"


def test_web_dir_is_found_in_the_checkout():
    assert playground.find_web_dir() == WEB


def test_outside_a_checkout_says_so(monkeypatch, tmp_path):
    fake = tmp_path / "site-packages" / "apfplan" / "playground.py"
    fake.parent.mkdir(parents=True)
    monkeypatch.setattr(playground, "__file__", str(fake))
    with pytest.raises(playground.PlaygroundError, match="installed outside a repository checkout"):
        playground.find_web_dir()


def test_serves_localhost_only_with_types_and_gzip():
    httpd = playground.make_server(0)
    assert httpd.server_address[0] == "127.0.0.1"
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{httpd.server_address[1]}/"
    try:
        with urllib.request.urlopen(base) as r:
            assert b"apfplan playground" in r.read()
        with urllib.request.urlopen(base + "apfplan.js") as r:
            assert r.headers["Content-Type"].startswith("text/javascript")
        if (WEB / "apfplan.wasm").is_file():
            req = urllib.request.Request(base + "apfplan.wasm", headers={"Accept-Encoding": "gzip"})
            with urllib.request.urlopen(req) as r:
                assert r.headers["Content-Type"] == "application/wasm" and r.headers["Content-Encoding"] == "gzip"
                assert gzip.decompress(r.read()) == (WEB / "apfplan.wasm").read_bytes()
    finally:
        httpd.shutdown()
        httpd.server_close()
