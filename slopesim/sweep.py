"""Workspace-scale sweeps on Dask (``slopesim sweep``)."""

__all__ = ["add_parsers"]


def add_parsers(sub):
    """Register this module's subcommands on the ``slopesim`` parser."""
