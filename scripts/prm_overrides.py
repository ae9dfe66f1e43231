"""Overrides of a deal.II parameter file: permeate refuses an entry set
twice, so an override of an entry the base file already sets replaces that
line in place; the other overrides are appended in their subsections."""


def _entries(lines):
    """(line, its code without the comment, 'Subsection/.../Entry' or None,
    the subsection path) for each line of a parameter file: comments after
    `#' dropped, names with their whitespace collapsed."""
    path = []
    for line in lines:
        code = line.split("#", 1)[0].strip()
        key = None
        if code.startswith("subsection "):
            path.append(" ".join(code[len("subsection "):].split()))
        elif code == "end":
            if path:
                path.pop()
        elif code.startswith("set ") and "=" in code:
            name = " ".join(code[4:code.index("=")].split())
            key = "/".join(path + [name])
        yield line, code, key, path


def read_entries(text):
    """The entries TEXT sets, as 'Subsection/.../Entry' -> value text."""
    return {key: code[code.index("=") + 1:].strip()
            for _, code, key, _ in _entries(text.splitlines()) if key}


def apply_overrides(text, overrides):
    """TEXT with each 'Subsection/.../Entry' (or 'Entry') of OVERRIDES set
    (a value None removes the line)."""
    pending = dict(overrides)
    out = []
    for line, code, key, _ in _entries(text.splitlines(keepends=True)):
        if key in pending and pending[key] is None:
            del pending[key]  # None: drop the line (the default holds)
            continue
        if key in pending:
            indent = line[:len(line) - len(line.lstrip())]
            name = key.split("/")[-1]
            out.append(f"{indent}set {name} = {pending.pop(key)}\n")
            continue
        out.append(line)
    if out and not out[-1].endswith("\n"):
        out.append("\n")
    pending = {k: v for k, v in pending.items() if v is not None}
    if pending:
        out.append("# overrides\n")
    for key, value in pending.items():
        parts = key.split("/")
        out += [f"subsection {s}\n" for s in parts[:-1]]
        out.append(f"  set {parts[-1]} = {value}\n")
        out.append("end\n" * (len(parts) - 1))
    return "".join(out)
