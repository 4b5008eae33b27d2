"""Deck variants for the benchmarks: change or add card parameters of a pakfsi deck (docs/deck.md).

The base deck is read once; a variant is the base text with some card parameters replaced and
missing cards appended. The inputs/ folder is never written: variants go to a scratch folder.
"""

import re

CARD_PREFIX = "*"
COMMENT_PREFIX = "**"


def parse_card_line(line):
    """Split a card line into (KEYWORD, [(NAME, value), ...]); None for data or comment lines.

    line: one deck line (str). Keyword and parameter names are returned upper case, values as
    written (stripped).
    """
    text = line.strip()
    if not text.startswith(CARD_PREFIX) or text.startswith(COMMENT_PREFIX):
        return None
    fields = [f.strip() for f in text[len(CARD_PREFIX):].split(",")]
    keyword = fields[0].upper()
    params = []
    for field in fields[1:]:
        if not field:
            continue
        name, _, value = field.partition("=")
        params.append((name.strip().upper(), value.strip()))
    return keyword, params


def format_card_line(keyword, params):
    """Write a card line `*KEYWORD, NAME=value, ...` from a keyword and a parameter list.

    keyword: card keyword (str, without the star); params: list of (name, value) pairs.
    """
    parts = [CARD_PREFIX + keyword] + ["%s=%s" % (name, value) for name, value in params]
    return ", ".join(parts)


def card_matches(parsed, keyword, where):
    """True when a parsed card line has the keyword and every (name, value) of `where`.

    parsed: result of parse_card_line; keyword: upper-case keyword; where: dict NAME -> value
    (values compared case-insensitively).
    """
    if parsed is None or parsed[0] != keyword:
        return False
    given = {name: value.lower() for name, value in parsed[1]}
    return all(given.get(name.upper()) == str(value).lower() for name, value in where.items())


def set_card(lines, keyword, params, where=None):
    """Return deck lines where the first card `keyword` (matching `where`) has `params` set.

    lines: list of deck lines (str, no newline); keyword: card keyword (any case, no star);
    params: dict NAME -> value to set (replaced when present, added otherwise);
    where: dict NAME -> value identifying the card (e.g. {"PART": "cylinder"}), or None.
    A card that is not in the deck is appended with `where` and `params` as its parameters.
    """
    keyword = keyword.upper()
    where = where or {}
    wanted = [(name.upper(), str(value)) for name, value in params.items()]
    result = list(lines)
    for index, line in enumerate(result):
        parsed = parse_card_line(line)
        if not card_matches(parsed, keyword, where):
            continue
        merged = list(parsed[1])
        for name, value in wanted:
            names = [n for n, _ in merged]
            if name in names:
                merged[names.index(name)] = (name, value)
            else:
                merged.append((name, value))
        result[index] = format_card_line(keyword, merged)
        return result
    new_params = [(name.upper(), str(value)) for name, value in where.items()] + wanted
    result.append(format_card_line(keyword, new_params))
    return result


def make_variant(base_text, changes):
    """Apply a list of card changes to a deck text and return the new text.

    base_text: the deck (str); changes: list of (keyword, params dict, where dict or None), each
    applied with set_card in order.
    """
    lines = base_text.splitlines()
    for keyword, params, where in changes:
        lines = set_card(lines, keyword, params, where)
    return "\n".join(lines) + "\n"


def card_value(text, keyword, name, where=None):
    """Value (str) of parameter `name` of the first card `keyword` matching `where`, else None.

    text: deck text; keyword, name: card keyword and parameter name (any case);
    where: dict NAME -> value identifying the card, or None.
    """
    for line in text.splitlines():
        parsed = parse_card_line(line)
        if card_matches(parsed, keyword.upper(), where or {}):
            return dict(parsed[1]).get(name.upper())
    return None


def self_check():
    """Check set_card on a small deck; raise AssertionError on a defect (run by --check)."""
    deck = "\n".join(["** c", "*MESH, SIZE=0.03, MIN_ANGLE=28",
                      "*REFINE, PART=wall, SIZE=0.1",
                      "*REFINE, PART=cylinder, SIZE=0.004, DISTANCE=0.005"])
    out = make_variant(deck, [("MESH", {"SIZE": 0.1}, None),
                              ("REFINE", {"SIZE": 0.002}, {"PART": "cylinder"}),
                              ("SOLVER", {"TYPE": "UMFPACK"}, None)])
    assert card_value(out, "MESH", "SIZE") == "0.1", out
    assert card_value(out, "MESH", "MIN_ANGLE") == "28", out
    assert card_value(out, "REFINE", "SIZE", {"PART": "wall"}) == "0.1", out
    assert card_value(out, "REFINE", "SIZE", {"PART": "cylinder"}) == "0.002", out
    assert card_value(out, "REFINE", "DISTANCE", {"PART": "cylinder"}) == "0.005", out
    assert card_value(out, "SOLVER", "TYPE") == "UMFPACK", out
    assert re.search(r"^\*\* c$", out, re.M), out
