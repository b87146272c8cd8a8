"""Login codes never reach a log: the `code` of `/login?code=…` is blanked in uvicorn's access log (and in any
other record that carries such an address)."""

from __future__ import annotations

import logging
import re

_CODE = re.compile(r"([?&]code=)[^&\s\"']*")
_LOGGERS = ("uvicorn.access", "uvicorn.error", "uvicorn", "")  # "": the root logger, whose handlers wmrlab's use


def redacted(text: str) -> str:
    return _CODE.sub(r"\1[redacted]", text)


class RedactLoginCodes(logging.Filter):
    """Rewrites a record's message and arguments with every `code=` value blanked; drops nothing."""

    def filter(self, record: logging.LogRecord) -> bool:
        if isinstance(record.msg, str):
            record.msg = redacted(record.msg)
        if isinstance(record.args, tuple):
            record.args = tuple(redacted(a) if isinstance(a, str) else a for a in record.args)
        elif isinstance(record.args, dict):
            record.args = {k: redacted(v) if isinstance(v, str) else v for k, v in record.args.items()}
        return True


def install() -> None:
    """Add the filter once to uvicorn's loggers and to their and the root logger's handlers (a logger's own
    filter sees only the records made on it, a handler's every record it writes), after uvicorn has configured
    its logging."""
    for name in _LOGGERS:
        logger = logging.getLogger(name)
        for target in (logger, *logger.handlers):
            if not any(isinstance(f, RedactLoginCodes) for f in target.filters):
                target.addFilter(RedactLoginCodes())
