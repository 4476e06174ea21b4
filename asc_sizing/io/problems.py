"""What is wrong with an input: one :class:`Problem` per finding, raised together as an
:class:`InputError` (the command line exits 2 on it)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an input file.

    Attributes
    ----------
    file : str
        The input as named in messages (``command line`` for an option, ``<stdin>`` for ``-``).
    line, column : int or None
        1-based position in the file, where there is one.
    field : str
        Dotted field path, column or option name; ``""`` for the whole input.
    message : str
        What was expected, in plain words.
    """

    file: str
    line: int | None  # 1-based
    column: int | None  # 1-based
    field: str  # dotted field path, "" for the whole document
    message: str

    def __str__(self) -> str:
        where = self.file
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        field = f" {self.field}:" if self.field else ""
        return f"{where}:{field} {self.message}"


class InputError(Exception):
    """Bad input: one or more problems, each with its location. The CLI exits 2 on it."""

    def __init__(self, problems: list[Problem]):
        super().__init__("\n".join(str(p) for p in problems))
        self.problems = problems


def problem(file: str, message: str, field: str = "", line: int | None = None, column: int | None = None) -> InputError:
    """An :class:`InputError` of one problem (``raise problem(path, "no such file")``)."""
    return InputError([Problem(file, line, column, field, message)])
