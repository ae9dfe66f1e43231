#!/usr/bin/python3
"""Plain code measures for permeate (issue 10).

Checks three limits over include/permeate/**/*.h, source/**/*.cc and
source/**/*.h:

  * no source file longer than --max-file lines (default 800, wc -l count);
  * no function longer than --max-function lines (default 120), counted
    from the first line of its signature (template<...> line included) to
    the line of its closing brace, both inclusive;
  * no class with more than --max-members member functions (default 30,
    issue 17; counted as below).

Functions are free functions, member functions (defined in or out of the
class body), constructors/destructors, operators and templates.  Lambdas
are part of their enclosing function and are not counted separately.

It also lists the classes with the most member functions: every function
a class or struct declares in its body in include/permeate/**/*.h and
source/**/*.h (constructors, destructor and operators included, deleted
ones not; overloads of one name count once; the members of a nested class
count for the nested class).

Usage: code_measures.py [ROOT] [--max-function N] [--max-file N]
                        [--max-members N]

ROOT defaults to the repository root (the parent of scripts/).  Prints the
ten longest functions, every violation and a summary line; exits 1 if there
is any violation, else 0.  Standard library only.

Parser: comments, string/char literals (raw strings included) and
preprocessor directives are blanked out (newlines kept), then braces are
walked with a stack.  An opening brace met at namespace or class scope is a
function body when the text before it (since the last ';', '{' or '}' at
that scope) holds a parameter list '(...)' followed only by qualifiers
(const, noexcept, override, final, &, ->type, ...) or by a constructor
initializer list, and the text is not a namespace/class/struct/union/enum
head, an 'extern "C"' block nor a '= ...' initializer.
"""

import argparse
import bisect
import os
import re
import sys

# --------------------------------------------------------------------------
# Cleaning: blank comments, literals and preprocessor directives.
# --------------------------------------------------------------------------

_IDENT_CHARS = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                   "0123456789_")
_RAW_PREFIXES = ("R", "u8R", "uR", "UR", "LR")


def _blank(s):
    """Same length as s, every character but newline replaced by a space."""
    return re.sub(r"[^\n]", " ", s)


def clean(text):
    """Return text with comments, string/char literal contents and
    preprocessor directives replaced by spaces.  Newlines are kept, so line
    numbers are unchanged; string literals keep their quotes ("")."""
    out = []
    i = 0
    n = len(text)
    at_line_start = True  # only whitespace seen since the last newline
    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        # preprocessor directive (with backslash continuations)
        if c == "#" and at_line_start:
            j = i
            while j < n:
                if text[j] == "\n":
                    if j > i and text[j - 1] == "\\":
                        j += 1
                        continue
                    break
                if text.startswith("/*", j):
                    k = text.find("*/", j + 2)
                    j = n if k < 0 else k + 2
                    continue
                j += 1
            out.append(_blank(text[i:j]))
            i = j
            continue
        if c == "\n":
            out.append(c)
            at_line_start = True
            i += 1
            continue
        if c in " \t\r\f\v":
            out.append(c)
            i += 1
            continue
        at_line_start = False
        if c == "/" and nxt == "/":
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(_blank(text[i:j]))
            i = j
            continue
        if c == "/" and nxt == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(_blank(text[i:j]))
            i = j
            continue
        if c == '"':
            # raw string?  look back at the identifier run just emitted
            k = i
            while k > 0 and text[k - 1] in _IDENT_CHARS:
                k -= 1
            prefix = text[k:i]
            if prefix in _RAW_PREFIXES:
                m = re.compile(r'"([^()\\ \t\n]{0,16})\(').match(text, i)
                if m:
                    close = ")" + m.group(1) + '"'
                    j = text.find(close, m.end())
                    j = n if j < 0 else j + len(close)
                    out.append('"' + _blank(text[i + 1:j - 1]) + '"')
                    i = j
                    continue
            j = i + 1
            while j < n and text[j] != '"' and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append('"' + _blank(text[i + 1:j - 1]) + '"')
            i = j
            continue
        if c == "'":
            # digit separator (1'000'000) or char literal?
            k = i
            while k > 0 and text[k - 1] in _IDENT_CHARS:
                k -= 1
            if k < i and text[k].isdigit():
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != "'" and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append("'" + _blank(text[i + 1:j - 1]) + "'")
            i = j
            continue
        out.append(c)
        i += 1
    return "".join(out)


# --------------------------------------------------------------------------
# Classification of the text preceding a '{' at namespace / class scope.
# --------------------------------------------------------------------------

_TOKEN_RE = re.compile(
    r"""
      (?P<op>operator\s*(?:\(\s*\)|\[\s*\]|->\*?|<<=?|>>=?|<=>|&&|\|\||\+\+|--
                        |[-+*/%^&|~!=<>]=?|,|new(?:\s*\[\s*\])?|delete(?:\s*\[\s*\])?
                        |""\s*\w+
                        |[A-Za-z_][\w:<>,\s*&]*?(?=\s*\()))
    | (?P<id>~?[A-Za-z_]\w*)
    | (?P<num>\.?\d[\w.']*)
    | (?P<sym>::|->|\.\.\.|&&|[^\sA-Za-z_0-9])
    """,
    re.VERBOSE,
)

_HEAD_KEYWORDS = {"namespace", "class", "struct", "union", "enum"}
_CONTROL = {"if", "for", "while", "switch", "catch", "do", "else", "try"}
_NOT_NAMES = {"decltype", "alignas", "alignof", "sizeof", "noexcept",
              "__attribute__", "__declspec", "static_assert", "throw",
              "return", "typeid", "requires"} | _CONTROL
_QUALIFIERS = {"const", "volatile", "noexcept", "override", "final",
               "throw", "mutable", "constexpr", "try", "&", "&&"}
_ACCESS_RE = re.compile(r"^\s*(?:public|private|protected)\s*:(?!:)")


def tokenize(seg):
    toks = []
    for m in _TOKEN_RE.finditer(seg):
        kind = m.lastgroup
        toks.append((kind, m.group(kind), m.start()))
    return toks


def _match_paren(toks, i):
    """toks[i] is '('; return index of the matching ')' (or len(toks))."""
    depth = 0
    for j in range(i, len(toks)):
        v = toks[j][1]
        if v in ("(", "[", "{"):
            depth += 1
        elif v in (")", "]", "}"):
            depth -= 1
            if depth == 0:
                return j
    return len(toks)


def _qualifiers_ok(toks, j, n_end):
    """Is toks[j:n_end] a valid tail after a parameter list?  Returns
    'body' (function body follows), 'init' (constructor initializer list)
    or None."""
    while j < n_end:
        kind, v, _ = toks[j]
        if v == ":":
            return "init"
        if v == "->":
            # trailing return type: anything but '=' up to the brace
            if any(t[1] == "=" for t in toks[j:n_end]):
                return None
            return "body"
        if v in _QUALIFIERS:
            if v in ("noexcept", "throw") and j + 1 < n_end \
                    and toks[j + 1][1] == "(":
                j = _match_paren(toks, j + 1) + 1
                continue
            j += 1
            continue
        if v == "[" and j + 1 < n_end and toks[j + 1][1] == "[":
            # [[attribute]]
            j = _match_paren(toks, j) + 1
            continue
        if kind == "id" and v.isupper() and len(v) > 2:
            # a macro such as DEAL_II_DEPRECATED
            j += 1
            continue
        return None
    return "body"


def classify(seg):
    """Classify the text before an opening brace at declaration scope.

    Returns (kind, name, offset) where kind is one of 'function', 'init'
    (constructor initializer list still open: the '{' may be a member
    brace-initializer), 'scope' (namespace, class, struct, union,
    extern "C": its body is again a declaration scope) or 'other'
    (enum body, initializer, anything else: skipped as opaque).  offset is
    the position in seg where the declaration starts."""
    m = _ACCESS_RE.match(seg)
    while m:
        seg = " " * m.end() + seg[m.end():]
        m = _ACCESS_RE.match(seg)
    toks = tokenize(seg)
    if not toks:
        return ("other", None, 0)
    start = toks[0][2]
    i = 0
    # skip leading template<...> headers
    while i < len(toks) and toks[i][1] == "template" \
            and i + 1 < len(toks) and toks[i + 1][1] == "<":
        depth = 0
        j = i + 1
        while j < len(toks):
            v = toks[j][1]
            if v == "(":
                j = _match_paren(toks, j)
            elif v == "<":
                depth += 1
            elif v == ">":
                depth -= 1
            elif v == ">>":
                depth -= 2
            if depth <= 0:
                break
            j += 1
        i = j + 1
    body = toks[i:]
    if not body:
        return ("other", None, start)
    words = [t[1] for t in body]
    # heads of scopes / non-function blocks
    lead = [w for w in words[:6] if w not in ("typedef", "inline", "static",
                                              "export")]
    if lead and lead[0] in ("namespace",):
        return ("scope", None, start)
    if lead and lead[0] == "extern" and len(lead) > 1 and lead[1] == '"':
        return ("scope", None, start)
    if lead and lead[0] in ("class", "struct", "union"):
        return ("scope", None, start)
    if lead and lead[0] == "enum":
        return ("other", None, start)
    if lead and lead[0] in _CONTROL:
        return ("other", None, start)
    # candidate parameter lists: '(' at paren/angle depth 0 preceded by a
    # name.  The first one whose tail is valid wins.
    angle = 0
    k = 0
    while k < len(body):
        kind, v, _ = body[k]
        if v == "=":
            return ("other", None, start)  # initializer (incl. lambda)
        if v == "[":
            if k + 1 < len(body) and body[k + 1][1] == "[":
                k = _match_paren(body, k) + 1  # [[attribute]]
                continue
            return ("other", None, start)  # lambda, array
        if v == "<":
            angle += 1
        elif v == ">":
            angle = max(0, angle - 1)
        elif v == "(":
            close = _match_paren(body, k)
            prev = body[k - 1] if k > 0 else None
            if angle == 0 and prev is not None and (
                    prev[0] == "op" or
                    (prev[0] == "id" and prev[1] not in _NOT_NAMES) or
                    prev[1] == ">"):
                tail = _qualifiers_ok(body, close + 1, len(body))
                if tail is not None:
                    name = _qualified_name(body, k - 1)
                    return ("function" if tail == "body" else "init",
                            name, start)
            k = close + 1
            continue
        k += 1
    return ("other", None, start)


def _qualified_name(toks, j):
    """Name ending at toks[j], with Class:: (and template args) prefix."""
    kind, v, _ = toks[j]
    if kind == "op":
        rest = re.sub(r"\s+", " ", v[len("operator"):]).strip()
        if rest[:1].isalpha() or rest[:1] == "_":
            name = "operator " + rest
        else:
            name = "operator" + rest.replace(" ", "")
    elif v == ">":
        # Foo<dim>::bar<T>( ... : keep template args in the name
        depth = 0
        k = j
        while k >= 0:
            if toks[k][1] == ">":
                depth += 1
            elif toks[k][1] == "<":
                depth -= 1
                if depth == 0:
                    break
            k -= 1
        if k <= 0:
            return "?"
        j = k - 1
        kind, v, _ = toks[j]
        name = v
    else:
        name = v
    k = j - 1
    while k >= 1 and toks[k][1] == "::":
        q = k - 1
        if toks[q][1] == ">":  # Class<dim>::
            depth = 0
            while q >= 0:
                if toks[q][1] == ">":
                    depth += 1
                elif toks[q][1] == "<":
                    depth -= 1
                    if depth == 0:
                        break
                q -= 1
            q -= 1
        if q < 0 or toks[q][0] != "id":
            break
        name = toks[q][1] + "::" + name
        k = q - 1
    return name


# --------------------------------------------------------------------------
# Brace walk.
# --------------------------------------------------------------------------

def _match_brace(c, i):
    """c[i] == '{'; index of the matching '}' (or len(c) - 1)."""
    depth = 0
    n = len(c)
    j = i
    while j < n:
        ch = c[j]
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
            if depth == 0:
                return j
        j += 1
    return n - 1


def find_functions(text):
    """Return a list of (name, start_line, end_line) for text (1-based)."""
    c = clean(text)
    # line number of every offset, via the positions of newlines
    newlines = [m.start() for m in re.finditer("\n", c)]

    def line_of(pos):
        return bisect.bisect_left(newlines, pos) + 1

    funcs = []
    n = len(c)
    seg_start = 0  # start of the text preceding the next brace
    i = 0
    # Only braces met at declaration scope (file, namespace, class,
    # extern "C") are examined here; function bodies, enum bodies and
    # initializers are jumped over whole with _match_brace.
    while i < n:
        ch = c[i]
        if ch == ";":
            seg_start = i + 1
        elif ch == "}":
            seg_start = i + 1
        elif ch == "{":
            seg = c[seg_start:i]
            kind, name, off = classify(seg)
            if kind == "scope":
                seg_start = i + 1
            elif kind == "init":
                # in a constructor initializer list: a '{' right after an
                # identifier or '>' is a member brace-initializer, a '{'
                # after ')' or '}' starts the body.
                k = i - 1
                while k >= seg_start and c[k].isspace():
                    k -= 1
                prev = c[k] if k >= seg_start else ""
                if prev in (")", "}"):
                    kind = "function"
                else:
                    j = _match_brace(c, i)
                    # keep the segment open; do not let this '}' reset it
                    i = j + 1
                    continue
            if kind == "function":
                j = _match_brace(c, i)
                funcs.append((name or "?", line_of(seg_start + off),
                              line_of(j)))
                i = j + 1
                seg_start = i
                continue
            if kind == "other":
                j = _match_brace(c, i)
                # an enum body or '= {...}' initializer: the declaration
                # goes on until its ';'
                i = j + 1
                continue
        i += 1
    return funcs


_CLASS_HEAD = re.compile(r"\b(class|struct)\s+([A-Za-z_]\w*)\s*(final\s*)?(:[^{;]*)?$")


def class_members(text):
    """Return [(class name, line, sorted member function names)] for the
    classes and structs defined in text (nested ones separately)."""
    c = clean(text)
    newlines = [m.start() for m in re.finditer("\n", c)]
    out = []

    def scan(start, end, depth_name):
        """Walk c[start:end]; collect the function names declared at this
        scope if depth_name (a class), recurse into nested classes."""
        names = set()
        seg_start = start
        i = start
        while i < end:
            ch = c[i]
            if ch in ";}":
                seg = c[seg_start:i]
                if depth_name:
                    _add_declaration(seg, names)
                seg_start = i + 1
            elif ch == "{":
                seg = c[seg_start:i]
                j = _match_brace(c, i)
                m = _CLASS_HEAD.search(seg.strip())
                if m and "(" not in seg:
                    line = bisect.bisect_left(newlines, i) + 1
                    nested = scan(i + 1, j, m.group(2))
                    out.append((m.group(2), line, sorted(nested)))
                elif "namespace" in seg.split() or 'extern "' in seg:
                    scan(i + 1, j, None)
                elif depth_name:
                    _add_declaration(seg, names)  # an inline definition
                i = j + 1
                seg_start = i
                continue
            i += 1
        return names

    scan(0, len(c), None)
    return out


def _add_declaration(seg, names):
    """The function a member declaration segment declares, into names."""
    seg = re.sub(r"\b(public|private|protected)\s*:", " ", seg)
    if "(" not in seg or "= delete" in seg or "=delete" in seg:
        return
    head = seg[:seg.index("(")]
    if "=" in head or re.search(r"\b(using|typedef|friend|return)\b", head):
        return
    m = re.search(r"(operator\s*\S+|~?[A-Za-z_]\w*)\s*$", head)
    if m:
        names.add(re.sub(r"\s+", "", m.group(1)))


# --------------------------------------------------------------------------
# Driver.
# --------------------------------------------------------------------------

def collect_files(root):
    files = []
    for sub, exts in (("include/permeate", (".h",)),
                      ("source", (".cc", ".h"))):
        top = os.path.join(root, sub)
        for dirpath, dirnames, filenames in os.walk(top):
            dirnames.sort()
            for f in sorted(filenames):
                if f.endswith(exts):
                    files.append(os.path.join(dirpath, f))
    return files


def main(argv):
    default_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(
        description="Report source files and functions over length limits.")
    ap.add_argument("root", nargs="?", default=default_root,
                    help="repository root (default: parent of scripts/)")
    ap.add_argument("--max-function", type=int, default=120, metavar="N",
                    help="maximum function length in lines (default 120)")
    ap.add_argument("--max-file", type=int, default=800, metavar="N",
                    help="maximum file length in lines (default 800)")
    ap.add_argument("--top", type=int, default=10, metavar="N",
                    help="how many of the longest functions to list")
    ap.add_argument("--max-members", type=int, default=30, metavar="N",
                    help="member functions per class reported above (30)")
    ap.add_argument("--list", action="store_true",
                    help="also list every function found (parser check)")
    args = ap.parse_args(argv)

    root = os.path.abspath(args.root)
    files = collect_files(root)
    if not files:
        print("code_measures: no source files under %s" % root,
              file=sys.stderr)
        return 2

    file_lengths = []
    functions = []  # (length, rel, line, name)
    classes = []  # (members, rel, line, name)
    for path in files:
        rel = os.path.relpath(path, root)
        with open(path, encoding="utf-8", errors="replace") as fh:
            text = fh.read()
        file_lengths.append((text.count("\n"), rel))
        for name, start, end in find_functions(text):
            functions.append((end - start + 1, rel, start, name))
        if path.endswith(".h"):
            for name, line, members in class_members(text):
                classes.append((len(members), rel, line, name))

    if args.list:
        for length, rel, line, name in sorted(functions,
                                              key=lambda t: (t[1], t[2])):
            print("%s:%d\t%d\t%s" % (rel, line, length, name))
        print()
    functions.sort(key=lambda t: (-t[0], t[1], t[2]))
    file_lengths.sort(key=lambda t: (-t[0], t[1]))

    def loc(rel, line):
        return "%s:%d" % (rel, line)

    w = max([len(loc(f[1], f[2])) for f in functions[:args.top]] + [8])
    print("Longest functions (%d functions in %d files):"
          % (len(functions), len(files)))
    print("  %6s  %-*s  %s" % ("lines", w, "location", "function"))
    for length, rel, line, name in functions[:args.top]:
        print("  %6d  %-*s  %s" % (length, w, loc(rel, line), name))
    print()

    classes.sort(key=lambda t: (-t[0], t[1], t[2]))
    print("Classes with the most member functions (%d classes):"
          % len(classes))
    for members, rel, line, name in classes[:args.top]:
        print("  %6d  %-*s  %s" % (members, w, loc(rel, line), name))
    over = [k for k in classes if k[0] > args.max_members]
    print("  classes over %d member functions: %d%s"
          % (args.max_members, len(over),
             "" if not over else " (" + ", ".join(k[3] for k in over) + ")"))
    print()

    bad_files = [f for f in file_lengths if f[0] > args.max_file]
    bad_funcs = [f for f in functions if f[0] > args.max_function]
    print("Violations:")
    if not bad_files and not bad_funcs and not over:
        print("  none")
    for members, rel, line, name in over:
        print("  class     %-*s  %5d member functions > %d  %s"
              % (w, loc(rel, line), members, args.max_members, name))
    for length, rel in bad_files:
        print("  file      %-*s  %5d lines > %d"
              % (w, rel, length, args.max_file))
    for length, rel, line, name in bad_funcs:
        print("  function  %-*s  %5d lines > %d  %s"
              % (w, loc(rel, line), length, args.max_function, name))
    print()

    if functions:
        lf = functions[0]
        longest_func = "%s (%d lines) in %s" % (lf[3], lf[0], lf[1])
    else:
        longest_func = "none"
    lfile = file_lengths[0]
    print("files over %d lines: %d; functions over %d lines: %d; "
          "longest function: %s; longest file: %s (%d lines)"
          % (args.max_file, len(bad_files), args.max_function,
             len(bad_funcs), longest_func, lfile[1], lfile[0]))
    return 1 if bad_files or bad_funcs or over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
