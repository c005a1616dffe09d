"""CSV tables of the tools (tools/stickslip.py --table and --ensemble write them; --fit,
--power and tools/figures.py read them back), with the --where filter both commands offer."""
import csv


def matches(row, where):
    """Whether row (a dict of strings) passes every (COL, VALUES) of where: its COL is one of
    the comma-separated VALUES ('0.1,': 0.1 or empty; '': empty; a missing COL never passes)."""
    return all(row.get(col) in values.split(",") for col, values in where)


def read_rows(paths, where=()):
    """The rows (dicts of strings) of the CSV files paths, in order, that pass where."""
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            rows += [r for r in csv.DictReader(f) if matches(r, where)]
    return rows


def where_option(parser, what=""):
    """Add --where COL VALUES (repeatable) to an argparse parser; what: the end of its help."""
    parser.add_argument("--where", nargs=2, action="append", default=[], metavar=("COL", "VALUES"),
                        help="only rows whose COL is one of the comma-separated VALUES "
                             "('0.1,' : 0.1 or empty)" + what)
