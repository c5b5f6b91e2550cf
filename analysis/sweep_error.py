"""The error of a sweep's (or a map's) input that cannot run: a bad spec, output directory,
scheduler or results file to re-key. A ValueError: ``evs`` reports it in one line, exit 2."""


class SweepError(ValueError):
    """A sweep spec that cannot run, with the key that makes it so."""
