"""The exception orient raises for a file it cannot read or write."""

__all__ = ["FileFormatError"]


class FileFormatError(ValueError):
    """A file orient could not read (or a result it could not write): the message, and where.

    Attributes
    ----------
    message : str
        What went wrong, naming what was expected and what was found.
    path : str
        The file (empty when there is none).
    line, column : int
        1-based position in the file; 0 when not applicable.
    """

    def __init__(self, message, path="", line=0, column=0):
        self.message, self.path, self.line, self.column = message, path, int(line), int(column)
        where = path
        if path and line:
            where += f":{line}" + (f":{column}" if column else "")
        super().__init__(f"{where}: {message}" if where else message)

    def __reduce__(self):
        return FileFormatError, (self.message, self.path, self.line, self.column)
