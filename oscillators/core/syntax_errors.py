"""What is wrong with a typed formula that Python's parser refuses, said in the formula's terms.

:func:`oscillators.core.formula.parse` reads text with :func:`ast.parse`; when that fails,
:func:`describe` says why in words a student can act on: a trailing operator
(``"a/2 - a^3/8 +"``), two operators in a row, a bracket never closed or never opened, a
product written without ``*`` (``"2a"``), an equation instead of an expression, a
character that has no place in a formula. Only text Python cannot parse reaches it.

Why not Python's own messages or :mod:`tokenize`: Python's ``SyntaxError`` speaks of Python
("invalid syntax. Perhaps you forgot a comma?"), and neither it nor :mod:`tokenize` knows
the characters a formula may contain that Python does not (``^``, ``×``, ``²``); the
tokenizer's handling of malformed text also changes between Python versions. A scan of
the five kinds of token a formula has (numbers, names, operators, brackets, commas) is
all that is needed, so it is written here.

Examples
--------
>>> describe("a/2 - a^3/8 +")
"the formula ends with '+': a term is missing after it"
>>> describe("(a/2 - 1")
"the first '(' is never closed: add a ')'"
>>> describe("a b + 1")
"'a b' is a product without its '*': write 'a*b'"

Messages name operators and brackets and say which they are (in words), but never repeat a
number: a checker's message must not seem to reveal a reference value.
"""

from __future__ import annotations

import keyword
import re
from dataclasses import dataclass

__all__ = ["describe"]

#: Operators that need a term on both sides, and those that may also stand before one.
_BINARY = {"*", "/", "**", "^", "×", "·", "⋅", "÷"}
_SIGNS = {"+", "-", "−"}
_PAIRS = {"(": ")", "[": "]", "{": "}"}

_TOKEN = re.compile(r"""
    (?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<name>[^\W\d²³⁴][^\W²³⁴]*)
  | (?P<op>\*\*|==|[-+*/^×·⋅÷−=])
  | (?P<open>[(\[{])
  | (?P<close>[)\]}])
  | (?P<comma>,)
  | (?P<sup>[²³⁴])
  | (?P<space>\s+)
  | (?P<other>.)
""", re.VERBOSE)


@dataclass(frozen=True)
class _Token:
    kind: str  # num, name, op, open, close, comma, sup, other
    text: str
    start: int

    @property
    def end(self) -> int:
        return self.start + len(self.text)


def _tokens(text: str) -> list[_Token]:
    return [_Token(kind=m.lastgroup or "other", text=m.group(), start=m.start())
            for m in _TOKEN.finditer(text) if m.lastgroup != "space"]


_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
             "ninth", "tenth")


def _unquotable(text: str) -> bool:
    """Whether ``text`` holds a digit: a message never repeats a number (not even a
    position), as a checker's message must not seem to reveal a reference value."""
    return any(c in "0123456789" for c in text)


def _which(tokens: list[_Token], tok: _Token) -> str:
    """``"the second '('"``: the bracket named by its rank among its kind, in words."""
    rank = sum(t.text == tok.text for t in tokens if t.start < tok.start)
    return f"the {_ORDINALS[rank]} {tok.text!r}" if rank < len(_ORDINALS) else (
        f"a {tok.text!r}")


def _side(tok: _Token) -> str:
    if _unquotable(tok.text):
        return "a number" if tok.kind == "num" else "a term"
    return repr(tok.text)


def _operand_end(tok: _Token) -> bool:
    return tok.kind in ("num", "name", "close", "sup")


def _brackets(tokens: list[_Token]) -> str | None:
    stack: list[_Token] = []
    for tok in tokens:
        if tok.kind == "open":
            stack.append(tok)
        elif tok.kind == "close":
            if not stack:
                return f"{_which(tokens, tok)} has no matching opening bracket: remove it"
            opened = stack.pop()
            if _PAIRS[opened.text] != tok.text:
                return (f"{_which(tokens, opened)} is closed by {tok.text!r}: use "
                        f"{_PAIRS[opened.text]!r}")
    if stack:
        opened = stack[-1]
        return f"{_which(tokens, opened)} is never closed: add a {_PAIRS[opened.text]!r}"
    return None


def _pair(text: str, prev: _Token | None, tok: _Token | None) -> str | None:
    """The problem of two neighbouring tokens (None: the start or the end of the text)."""
    if tok is not None and tok.kind == "other":
        return f"the character {tok.text!r} has no place in a formula"
    if tok is not None and tok.kind == "name" and keyword.iskeyword(tok.text):
        return f"{tok.text!r} is a word of Python, not of a formula"
    if prev is not None and tok is not None and prev.kind == tok.kind == "num" and (
            prev.end == tok.start):
        return "a number has more than one decimal point or exponent"
    if tok is not None and tok.text in ("=", "=="):
        return "this is an equation: give only the expression (no '=')"
    if tok is None:
        if prev is None:
            return "the text is empty"
        if prev.kind == "op":
            return f"the formula ends with {prev.text!r}: a term is missing after it"
        return None
    if tok.kind == "op" and tok.text in _BINARY:
        if prev is None:
            return f"the formula starts with {tok.text!r}: a term is missing before it"
        if prev.kind == "op":
            return (f"{prev.text!r} is directly followed by {tok.text!r}: a term is missing "
                    "between them")
        if prev.kind in ("open", "comma"):
            return f"{tok.text!r} follows {prev.text!r}: a term is missing before it"
    if prev is not None and prev.kind == "op" and tok.kind in ("close", "comma"):
        return f"{prev.text!r} is followed by {tok.text!r}: a term is missing after it"
    if prev is not None and prev.kind == "comma" and tok.kind in ("close", "comma"):
        return f"{prev.text!r} is followed by {tok.text!r}: a value is missing"
    if prev is not None and prev.kind == "open" and tok.kind == "close":
        return f"the brackets {prev.text + tok.text!r} are empty"
    if prev is not None and _operand_end(prev) and tok.kind in ("num", "name", "open"):
        if prev.kind == "name" and tok.kind == "open":
            return None  # a function call
        typed, meant = text[prev.start:tok.end], prev.text + "*" + tok.text
        if _unquotable(typed):
            return (f"a '*' is missing between {_side(prev)} and {_side(tok)}: write products "
                    "with *")
        return f"{typed!r} is a product without its '*': write {meant!r}"
    return None


def describe(text: str) -> str:
    """Why ``text``, which Python's parser refuses, is not a formula.

    Parameters
    ----------
    text : str
        The formula as typed (``^``, ``×``, ``²`` and the like allowed).

    Returns
    -------
    str
        One sentence naming the first problem found: unbalanced brackets, an operator with
        a term missing before or after it, a product without ``*``, an equation, a stray
        character; otherwise a general advice.

    Examples
    --------
    >>> describe("a*)(")
    "the first ')' has no matching opening bracket: remove it"
    >>> describe("a + * b")
    "'+' is directly followed by '*': a term is missing between them"
    >>> describe("x = 1")
    "this is an equation: give only the expression (no '=')"
    """
    tokens = _tokens(text)
    found = _brackets(tokens)
    if found:
        return found
    terms: list[_Token] = []  # a superscript power joins the term it raises: a²
    for tok in tokens:
        if tok.kind == "sup" and terms and _operand_end(terms[-1]):
            last = terms.pop()
            tok = _Token(kind=last.kind, text=last.text + tok.text, start=last.start)
        terms.append(tok)
    for prev, tok in zip([None, *terms], [*terms, None], strict=True):
        found = _pair(text, prev, tok)
        if found:
            return found
    return ("this is not a formula: write it with numbers, names, + - * / and ** (or ^), "
            "products with * and powers with **")
