"""The machinery of generate.py: a case, where its markers are, how it is written.

A case's source marks each expected error with «» (or «1», «2», ... when there
are several): the marker is removed and its line and column (bytes, 1-based)
become the case's `// expect-error-at: LINE:COL: TEXT` line. Raw bytes are
written as surrogate escapes ("\\udcff" is the byte 0xff).
"""
import pathlib
import re

MARKER = re.compile("«([0-9]*)»")


class Case:
    def __init__(self, family, name, what, source, errors=(), accepted=None, command=None, known=None,
                 args=None, trailer=False, inputs=None):
        self.family = family
        self.name = name
        self.what = what
        self.source = source
        self.errors = list(errors)  # (marker id or a literal "path:L:C"/"chitin", substring)
        self.accepted = accepted
        self.command = command
        self.known = known
        self.args = args
        self.trailer = trailer  # expectations after the source (a BOM must come first)
        self.inputs = inputs or {}  # name -> text of files under <family>/inputs/
        if bool(self.errors) == bool(accepted):
            raise ValueError(f"{family}/{name}: give either errors or accepted=")


def strip_markers(source):
    """Returns the source without markers and {marker id: (line, column)}."""
    positions = {}
    out = []
    line, column, last = 1, 1, 0
    for m in MARKER.finditer(source):
        chunk = source[last:m.start()]
        out.append(chunk)
        raw = chunk.encode("utf-8", "surrogateescape")
        newlines = raw.count(b"\n")
        if newlines:
            line += newlines
            column = len(raw) - raw.rfind(b"\n")
        else:
            column += len(raw)
        positions[m.group(1)] = (line, column)
        last = m.end()
    out.append(source[last:])
    return "".join(out), positions


def render(case):
    body, positions = strip_markers(case.source)
    directives = [f"// {case.family}: {case.what}"]
    if case.command:
        directives.append(f"// command: {case.command}")
    if case.args:
        directives.append(f"// args: {case.args}")
    if case.known:
        directives.append(f"// known-failure: {case.known}")
    if case.accepted:
        directives.append(f"// expect: accepted ({case.accepted})")
    offset = 0 if case.trailer else len(directives) + len(case.errors)
    for where, text in case.errors:
        if where in positions:
            line, column = positions[where]
            where = f"{line + offset}:{column}"
        elif MARKER.fullmatch(f"«{where}»"):
            raise ValueError(f"{case.family}/{case.name}: no marker «{where}» in the source")
        directives.append(f"// expect-error-at: {where}: {text}")
    header = "\n".join(directives) + "\n"
    text = body + ("" if body.endswith("\n") else "\n") + header if case.trailer else header + body
    return text.encode("utf-8", "surrogateescape")


def write_all(cases, root):
    root = pathlib.Path(root)
    seen = set()
    counters = {}
    for case in cases:
        n = counters.get(case.family, 0) + 1
        counters[case.family] = n
        path = root / case.family / f"{n:03d}_{case.name}.chitin"
        if path in seen:
            raise ValueError(f"duplicate case {path}")
        seen.add(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        case.source = case.source.replace("@SELF@", path.name)
        path.write_bytes(render(case))
        for name, text in case.inputs.items():
            aux = root / case.family / "inputs" / name
            aux.parent.mkdir(parents=True, exist_ok=True)
            aux.write_bytes(text.encode("utf-8", "surrogateescape"))
    return counters
