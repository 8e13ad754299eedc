"""Reading deck text safely: a regular file of UTF-8 text, YAML without duplicate keys, and no
alias expansion beyond a bound.

Each refusal is a `DeckTextError` (the loader turns it into a DeckError, exit status 2), raised
before anything slow can happen: a FIFO would block `open()` for ever, and a YAML alias bomb
(`b: &b [*a, *a, ...]` nested a few levels) is cheap to compose but explodes when validated.
"""
from __future__ import annotations

import os
import re
import stat
from pathlib import Path

import yaml

MAX_DECK_BYTES = 16 * 2**20     # a deck is a page of YAML; a larger "deck" is the wrong file
MAX_EXPANDED_NODES = 200_000    # YAML nodes after expanding aliases (real decks: a few hundred)
_MERGE_TAG = "tag:yaml.org,2002:merge"


class DeckTextError(ValueError):
    """Deck text that cannot be read as a YAML deck; the message names the file or the line."""


def read_text(path: Path) -> str:
    """The deck file's text; refuses FIFOs, devices, directories, huge and non-UTF-8 files."""
    try:
        info = os.stat(path)  # stat never blocks, unlike opening a FIFO
    except OSError as err:
        raise DeckTextError(f"cannot read deck '{path}': {err.strerror}") from None
    if not stat.S_ISREG(info.st_mode):
        raise DeckTextError(f"cannot read deck '{path}': it is {_kind(info.st_mode)}, "
                            "not a regular file")
    if info.st_size > MAX_DECK_BYTES:
        raise DeckTextError(f"deck '{path}' is {info.st_size} bytes; a deck is YAML text "
                            f"(at most {MAX_DECK_BYTES} bytes)")
    try:
        # O_NONBLOCK: should the file be swapped for a FIFO after the stat, open still returns
        with open(os.open(path, os.O_RDONLY | os.O_NONBLOCK), "rb") as handle:
            data = handle.read(MAX_DECK_BYTES + 1)
    except OSError as err:
        raise DeckTextError(f"cannot read deck '{path}': {err.strerror}") from None
    return decode(data, f"deck '{path}'")


def decode(data: bytes, what: str) -> str:
    if b"\0" in data:
        raise DeckTextError(f"{what} is not text (it holds NUL bytes at offset {data.index(0)})")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise DeckTextError(f"{what} is not UTF-8 text (byte 0x{data[err.start]:02x} at offset "
                            f"{err.start}); save it as UTF-8, or write 'u' for 'µ'") from None


def _kind(mode: int) -> str:
    for test, name in ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"),
                       (stat.S_ISSOCK, "a socket"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device")):
        if test(mode):
            return name
    return "not a file"


class _Refusal(Exception):
    """Raised inside the YAML loader; `parse` adds the name of the text."""


class _DeckLoader(yaml.SafeLoader):
    """SafeLoader that refuses a key given twice in one mapping (YAML would keep the last)."""

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen = {}
            for key_node, _ in node.value:
                if key_node.tag == _MERGE_TAG:
                    continue  # `<<: *defaults` may be overridden: that is what merging is for
                key = self.construct_object(key_node, deep=True)
                line = key_node.start_mark.line + 1
                try:
                    first = seen.get(key)
                    seen.setdefault(key, line)
                except TypeError:
                    continue  # an unhashable key: SafeConstructor reports it
                if first is not None:
                    raise _Refusal(f"duplicate key '{key}' (line {line}, first given on "
                                        f"line {first}); YAML would silently keep the last")
        return super().construct_mapping(node, deep)


# Booleans as YAML 1.2 has them, true and false only: YAML 1.1 (PyYAML's default) also reads
# on/off/yes/no/y/n as booleans, so `gradient_correction: off` arrived as False and was refused
# as "False" for a key whose choices are words.  Boolean keys still accept those words (pydantic).
_DeckLoader.yaml_implicit_resolvers = {
    first: [(tag, pattern) for tag, pattern in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_DeckLoader.add_implicit_resolver("tag:yaml.org,2002:bool",
                                  re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))


def parse(text: str, what: str):
    """The YAML document in `text` (None when empty); `what` names it in error messages."""
    loader = _DeckLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        if _expanded_size(node, {}, set()) > MAX_EXPANDED_NODES:
            raise _Refusal(f"YAML aliases expand to more than {MAX_EXPANDED_NODES} values "
                           "(an alias bomb?)")
        return loader.construct_document(node)
    except _Refusal as err:
        raise DeckTextError(f"{what}: {err}") from None
    except yaml.YAMLError as err:
        raise DeckTextError(f"{what} is not valid YAML: {' '.join(str(err).split())}") from None
    except RecursionError:
        raise DeckTextError(f"{what}: YAML nested too deeply") from None
    finally:
        loader.dispose()


def _expanded_size(node, sizes: dict, open_nodes: set) -> int:
    """Number of values `node` stands for once every alias is expanded (memoised per node, so
    a bomb is measured in time linear in its text)."""
    key = id(node)
    if key in sizes:
        return sizes[key]
    if key in open_nodes:
        raise _Refusal("a YAML alias refers to a value that contains it (recursive alias)")
    if isinstance(node, yaml.ScalarNode):
        return 1
    open_nodes.add(key)
    children = node.value if isinstance(node, yaml.SequenceNode) else \
        [item for pair in node.value for item in pair]
    total = 1
    for child in children:
        total += _expanded_size(child, sizes, open_nodes)
        if total > MAX_EXPANDED_NODES:
            break
    open_nodes.discard(key)
    sizes[key] = total
    return total
