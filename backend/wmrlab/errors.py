"""The one exception root of wmrlab; lower-level errors are translated to these at the boundary."""


class WmrlabError(Exception):
    """Base of every error wmrlab raises on purpose."""


class UsageError(WmrlabError):
    """The command or call was given something wrong (a flag, a file, a document, an id): exit code 2.

    Any other WmrlabError is a failure while running (a database that is missing or behind, a server that does
    not answer, a file that cannot be written): exit code 1.
    """


VALUE_PREFIX = 100  # characters of a value an error echoes at the most


def short_value(value: object) -> object:
    """`value` as an error echoes it: itself when short, else a prefix of its text saying how long it was (a
    huge or deeply nested value given on purpose never comes back whole)."""
    import reprlib

    if isinstance(value, (bytes, bytearray)):
        value = bytes(value).decode("utf-8", "replace") if len(value) <= VALUE_PREFIX else value
    if isinstance(value, str):  # the slack keeps a value shortened already as it is
        return value if len(value) <= VALUE_PREFIX + 40 else f"{value[:VALUE_PREFIX]}… ({len(value):,} characters)"
    if isinstance(value, bool) or value is None or isinstance(value, float):
        return value
    if isinstance(value, int):
        return value if value.bit_length() <= 256 else f"an integer of {value.bit_length():,} bits"
    bounded = reprlib.Repr()  # its "..." marks what it left out, a nesting below 4 levels included
    bounded.maxlevel, bounded.maxstring, bounded.maxlong, bounded.maxother = 4, 40, 40, 40
    bounded.maxtuple = bounded.maxlist = bounded.maxdict = bounded.maxset = 8
    text = bounded.repr(value)
    if "..." not in text and len(text) <= VALUE_PREFIX:
        return value
    size = f"{type(value).__name__} of {len(value):,} items" if hasattr(value, "__len__") else type(value).__name__
    return f"{text[:VALUE_PREFIX]}… ({size})"


class SpecError(UsageError, ValueError):
    """Invalid user input: names the field, the value given (a short prefix of a long one) and what is
    allowed."""

    def __init__(self, field: str, value: object, allowed: str):
        self.field = field
        self.value = short_value(value)
        self.allowed = allowed
        super().__init__(f"{field}: got {self.value!r}; {allowed}")


class FormulaError(UsageError, ValueError):
    """A trajectory formula that the safe parser rejects."""


class ConflictError(WmrlabError):
    """A state change, or a result asked for, that the record's current state does not allow (the API's
    409)."""
