"""The one error type of the generator, formatted as a single line."""


def one_line(text):
    """Unprintable characters of registry text escaped (a newline, NEL or U+2028
    inside a name), so the error stays on one line; found by
    generator/tests/fuzz_registry.py."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


class GenError(Exception):
    """A user-facing error: where it happened and what went wrong.

    `where` is "file:line" (line optional); `element` names the XML element
    involved, e.g. "<command glFoo>".
    """

    def __init__(self, message, file=None, line=None, element=None):
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.element = element

    def __str__(self):
        parts = []
        if self.file:
            parts.append(self.file if self.line is None else f"{self.file}:{self.line}")
        if self.element:
            parts.append(self.element)
        parts.append(self.message)
        return one_line(": ".join(parts))
