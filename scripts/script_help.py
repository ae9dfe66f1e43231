"""-h / --help for the scripts of scripts/: print the script's docstring (its
usage, options and what it measures) and stop before it runs anything."""
import sys


def answer_help(doc):
    """Print DOC and exit 0 when the command line asks for help."""
    if any(a in ("-h", "--help") for a in sys.argv[1:]):
        print((doc or "").strip())
        sys.exit(0)
