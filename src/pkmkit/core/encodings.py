"""Model files as exporters write them: the bytes of a URDF or a sidecar to text.

CAD exporters, xacro and hand editors write the same XML in many ways: with or without
an XML declaration, in UTF-8 or another declared encoding, with a byte-order mark, with
CRLF line ends. :func:`decode_model_text` reads every one of them to the same text, and
leaves the XML declaration out (its encoding is spent once the bytes are decoded, and a
parser given text must not decode it again); the line it stood on stays, empty, so that
a parser's line numbers still point into the file.
"""

from __future__ import annotations

import codecs
import re

from ..errors import ModelFileError

__all__ = ["decode_model_text"]

_BOMS = (
    (codecs.BOM_UTF32_LE, "utf-32-le"),
    (codecs.BOM_UTF32_BE, "utf-32-be"),
    (codecs.BOM_UTF8, "utf-8"),
    (codecs.BOM_UTF16_LE, "utf-16-le"),
    (codecs.BOM_UTF16_BE, "utf-16-be"),
)
_DECLARATION = re.compile(r"\A\s*<\?xml\b[^>]*\?>")
_ENCODING = re.compile(rb"""\A\s*<\?xml\b[^>]*?\bencoding\s*=\s*["']([A-Za-z0-9._-]+)["']""")


def decode_model_text(raw: bytes, source: str) -> str:
    """The text of a model file's bytes: by its byte-order mark, else by the encoding its
    XML declaration names, else UTF-8; CRLF and CR line ends become LF.

    Args:
        raw: The file's bytes.
        source: The file, for messages.

    Raises:
        ModelFileError: for an unknown declared encoding, or bytes that are not text in
            the encoding found.
    """
    encoding = "utf-8"
    for bom, name in _BOMS:
        if raw.startswith(bom):
            raw, encoding = raw[len(bom) :], name
            break
    else:
        declared = _ENCODING.match(raw)
        if declared is not None:
            encoding = declared.group(1).decode("ascii")
            try:
                codecs.lookup(encoding)
            except LookupError as err:
                raise ModelFileError(source, f"declares an unknown encoding '{encoding}'") from err
    try:
        text = raw.decode(encoding)
    except UnicodeDecodeError as err:
        name = "UTF-8" if codecs.lookup(encoding).name == "utf-8" else encoding
        raise ModelFileError(source, f"not {name} text ({err.reason})") from err
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    declaration = _DECLARATION.match(text)
    if declaration is not None:
        text = "\n" * declaration.group(0).count("\n") + text[declaration.end() :]
    return text
