"""The project's own errors: each carries a message in words for a person."""


class Tr10Error(Exception):
    """Base class: ``str(err)`` is a complete sentence fit to show a user."""


class InputError(Tr10Error, ValueError):
    """A value a user typed or a file gave is not usable; names the field."""

    def __init__(self, message: str, field: str | None = None):
        super().__init__(message)
        self.field = field


class CatalogError(InputError):
    """An unknown motor, delay or body tube; the message names the valid choices."""


class WorksheetFileError(Tr10Error):
    """A worksheet file cannot be read or written; names the file (and key, line)."""
