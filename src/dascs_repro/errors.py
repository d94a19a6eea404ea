"""The package's exception for an invalid configuration (re-exported by ``config``)."""

__all__ = ["ConfigError"]


class ConfigError(ValueError):
    """An invalid configuration; the message names the key."""
