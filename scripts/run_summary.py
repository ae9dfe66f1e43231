"""Shared pieces of the benchmark scripts (a library, not a command): the
`--set 'Sub/Entry=value'` overrides of their command lines and the timer
sections of a run's run_summary.txt."""
import re


def set_overrides(argv):
    """The scene overrides of every `--set 'Sub/Entry=value'` in ARGV, as
    {'Sub/Entry': 'value'}."""
    extra = {}
    for i, a in enumerate(argv):
        if a == "--set":
            key, value = argv[i + 1].split("=", 1)
            extra[key] = value
    return extra


def timer_sections(summary):
    """TimerOutput rows of a run summary's text: name -> wall seconds."""
    out = {}
    for m in re.finditer(r"^\| (.+?)\s+\|\s+\d+ \|\s+([0-9.e+-]+)s \|", summary, re.M):
        out[m.group(1)] = float(m.group(2))
    return out
