"""Parameter identification from measured joint torques (``slopesim identify``)."""

__all__ = ["add_parsers"]


def add_parsers(sub):
    """Register this module's subcommands on the ``slopesim`` parser."""
