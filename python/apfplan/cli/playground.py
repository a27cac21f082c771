"""``apfplan playground``: the browser playground (web/) served on localhost."""

from __future__ import annotations

import argparse

from ._common import EXIT_OK, UsageError, bounded_int

_port = bounded_int("--port", 0, 65535)


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("playground", help="serve the interactive playground (the core in the browser) on http://127.0.0.1:PORT/")
    q.add_argument("--port", type=_port, default=8000, help="port on 127.0.0.1 (default 8000; 0: any free port)")
    q.add_argument("--open", action="store_true", help="open it in a browser")
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..playground import PlaygroundError, serve

    try:
        serve(args.port, args.open)
    except PlaygroundError as e:
        raise UsageError(str(e)) from None
    return EXIT_OK
