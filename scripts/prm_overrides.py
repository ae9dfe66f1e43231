"""Overrides of a deal.II parameter file: permeate refuses an entry set
twice, so an override of an entry the base file already sets replaces that
line in place; the other overrides are appended in their subsections."""


def apply_overrides(text, overrides):
    """TEXT with each 'Subsection/.../Entry' (or 'Entry') of OVERRIDES set
    (a value None removes the line)."""
    pending = dict(overrides)
    out, path = [], []
    for line in text.splitlines(keepends=True):
        code = line.split("#", 1)[0].strip()
        if code.startswith("subsection "):
            path.append(" ".join(code[len("subsection "):].split()))
        elif code == "end":
            if path:
                path.pop()
        elif code.startswith("set ") and "=" in code:
            name = " ".join(code[4:code.index("=")].split())
            key = "/".join(path + [name])
            if key in pending and pending[key] is None:
                del pending[key]  # None: drop the line (the default holds)
                continue
            if key in pending:
                indent = line[:len(line) - len(line.lstrip())]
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
