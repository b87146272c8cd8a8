"""The ```sh and ```python blocks of the documentation pages, with how each is tested.

A block runs as written unless the line just before its fence says otherwise:
- `<!-- docs-test: help -->`: long-running or server commands; each `wmrlab …` line's command must exist and
  every `--option` it uses must appear in that command's `--help`;
- `<!-- docs-test: api -->`: requests to a running service; every URL's path and method must be an operation of
  the service's OpenAPI description;
- `<!-- docs-test: skip REASON -->`: not run (another host's tools, a placeholder); the reason is required.
A ```toml block is checked only when marked `<!-- docs-test: scenario -->` (or `tuning`, `campaign`,
`benchmark`): it must be a valid document of that kind.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

FENCE = re.compile(r"^```(\w+)[^\n]*\n(.*?)^```\s*$", re.S | re.M)
MARK = re.compile(r"<!-- docs-test: (help|api|skip|scenario|tuning|campaign|benchmark)(?: ([^>]*?))? -->\s*$")
LANGUAGES = ("sh", "python")
DOCUMENTS = ("scenario", "tuning", "campaign", "benchmark")


@dataclass(frozen=True)
class Block:
    page: str
    line: int
    language: str
    code: str
    mode: str  # "run" | "help" | "api" | "skip", or a document kind for a toml block
    reason: str = ""

    @property
    def id(self) -> str:
        return f"{self.page}:{self.line}"


def blocks(pages: Path) -> list[Block]:
    """Every sh and python block under `pages`, in page and line order."""
    return [block for path in sorted(pages.rglob("*.md"))
            for block in blocks_in(path, str(path.relative_to(pages)))]


def blocks_in(path: Path, page: str) -> list[Block]:
    """The sh and python blocks of one Markdown file, named `page`."""
    found = []
    text = path.read_text()
    for match in FENCE.finditer(text):
        language = match.group(1)
        before = text[:match.start()].rstrip("\n").rsplit("\n", 1)[-1]
        mark = MARK.search(before)
        mode, reason = (mark.group(1), mark.group(2) or "") if mark else ("run", "")
        if language not in LANGUAGES and not (language == "toml" and mode in DOCUMENTS):
            continue
        found.append(Block(page, text[:match.start()].count("\n") + 1, language,
                           match.group(2), mode, reason))
    return found


def command_lines(code: str) -> list[str]:
    """The block's commands, continuation lines joined and comments dropped."""
    joined = re.sub(r"\\\n\s*", " ", code)
    return [line.split(" #")[0].strip() for line in joined.splitlines()
            if line.strip() and not line.lstrip().startswith("#")]
