"""The one exception root of wmrlab; lower-level errors are translated to these at the boundary."""


class WmrlabError(Exception):
    """Base of every error wmrlab raises on purpose."""


class SpecError(WmrlabError, ValueError):
    """Invalid user input: names the field, the value given and what is allowed."""

    def __init__(self, field: str, value: object, allowed: str):
        self.field = field
        self.value = value
        self.allowed = allowed
        super().__init__(f"{field}: got {value!r}; {allowed}")


class FormulaError(WmrlabError, ValueError):
    """A trajectory formula that the safe parser rejects."""
