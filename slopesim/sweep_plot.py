"""Maps of a sweep's result (``slopesim sweep-plot``)."""

__all__ = ["add_parsers"]


def add_parsers(sub):
    """Register this module's subcommands on the ``slopesim`` parser."""
