"""Experiment design and simulated measurements (``slopesim excite``, ``slopesim simulate-measurements``)."""

__all__ = ["add_parsers"]


def add_parsers(sub):
    """Register this module's subcommands on the ``slopesim`` parser."""
