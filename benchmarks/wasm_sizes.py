"""Where the browser module's bytes go: section sizes and the code section by crate.

    cargo build -p apfplan-wasm --target wasm32-unknown-unknown --profile wasm-names
    python3 benchmarks/wasm_sizes.py target/wasm32-unknown-unknown/wasm-names/apfplan_wasm.wasm [TOP]

Reads the module's name section (the `wasm-names` profile keeps it) and sums each function's
body by the crate its (legacy-mangled) name starts with; generic functions of core/alloc are
credited to the first of our dependencies their name mentions. TOP: also list the largest
functions. The numbers of docs/playground.md#size.
"""

from __future__ import annotations

import collections
import re
import sys

SECTIONS = {1: "type", 2: "import", 3: "function", 4: "table", 5: "memory", 6: "global", 7: "export", 9: "element",
            10: "code", 11: "data", 12: "data count"}
OURS = ("serde_saphyr", "granit_parser", "apfplan", "serde_json", "png", "annotate_snippets", "serde")


def leb(b: bytes, i: int) -> tuple[int, int]:
    r = s = 0
    while True:
        x = b[i]
        i += 1
        r |= (x & 0x7F) << s
        s += 7
        if x < 0x80:
            return r, i


def demangle(name: str) -> str:
    m = re.match(r"_ZN(.*)E$", name)
    if not m:
        return name
    s, parts = m.group(1), []
    while s and s[0].isdigit():
        digits = re.match(r"\d+", s)
        assert digits
        k = int(digits.group())
        s = s[len(digits.group()):]
        parts.append(s[:k])
        s = s[k:]
    return "::".join(parts)


def main() -> None:
    b = open(sys.argv[1], "rb").read()
    top = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    i, sizes, names, imported, code = 8, collections.Counter(), {}, 0, (0, 0)
    while i < len(b):
        sid = b[i]
        n, i = leb(b, i + 1)
        if sid == 0:
            nl, j = leb(b, i)
            custom = b[j:j + nl].decode()
            sizes["custom " + custom] += n
            if custom == "name":
                j += nl
                while j < i + n:
                    sub, sl = b[j], 0
                    sl, j = leb(b, j + 1)
                    if sub == 1:
                        cnt, k = leb(b, j)
                        for _ in range(cnt):
                            idx, k = leb(b, k)
                            ln, k = leb(b, k)
                            names[idx] = b[k:k + ln].decode("utf8", "replace")
                            k += ln
                    j += sl
        else:
            sizes[SECTIONS.get(sid, str(sid))] += n
        if sid == 2:  # imported functions come first in the function index space
            cnt, j = leb(b, i)
            for _ in range(cnt):
                for _ in range(2):
                    ln, j = leb(b, j)
                    j += ln
                kind = b[j]
                j += 1
                if kind == 0:
                    imported += 1
                    _, j = leb(b, j)
                elif kind in (1, 3):
                    j += 2 if kind == 3 else 1
                    if kind == 1:
                        flags = b[j - 1]
                        _, j = leb(b, j)
                        if flags & 1:
                            _, j = leb(b, j)
                else:
                    flags = b[j]
                    _, j = leb(b, j + 1)
                    if flags & 1:
                        _, j = leb(b, j)
        if sid == 10:
            code = (i, n)
        i += n
    print(", ".join(f"{k} {v:,} B" for k, v in sizes.items()))
    cnt, j = leb(b, code[0])
    funcs = []
    for f in range(cnt):
        ln, body = leb(b, j)
        funcs.append((body - j + ln, names.get(f + imported, f"func {f}")))
        j = body + ln
    by_crate, count = collections.Counter(), collections.Counter()
    for size, name in funcs:
        full = demangle(name)
        m = re.match(r"_ZN\d+(\w+?)(?:\d|\.\.|$)", name)
        crate = full.split("::")[0] if m else name.split("::")[0][:40]
        if crate in ("core", "alloc", "std") or crate.startswith("_"):
            crate += next((f"<{c}>" for c in OURS if c in full), "")
        by_crate[crate] += size
        count[crate] += 1
    print(f"code: {sum(s for s, _ in funcs):,} B in {len(funcs)} functions")
    for crate, size in by_crate.most_common(40):
        print(f"{size:9,} {count[crate]:5} {crate}")
    for size, name in sorted(funcs, reverse=True)[:top]:
        print(f"{size:9,} {demangle(name)[:150]}")


if __name__ == "__main__":
    main()
