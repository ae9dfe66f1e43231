"""-h / --help for the scripts of scripts/: print the script's docstring (its
usage, options and what it measures) and stop before it runs anything; and
refuse an option the script does not know (a misspelt `--count` would
otherwise run the defaults without a word)."""
import sys


def answer_help(doc, options=None):
    """Print DOC and exit 0 when the command line asks for help; with
    OPTIONS (the script's flags), exit 2 naming any other `--word'."""
    args = sys.argv[1:]
    if any(a in ("-h", "--help") for a in args):
        print((doc or "").strip())
        sys.exit(0)
    if options is None:
        return
    unknown = [a for a in args if a.startswith("--") and a not in options]
    if unknown:
        sys.stderr.write("%s: unknown option %s; the options are %s "
                         "(--help for their meaning)\n"
                         % (sys.argv[0], ", ".join(unknown),
                            ", ".join(sorted(options))))
        sys.exit(2)
