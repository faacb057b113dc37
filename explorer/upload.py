"""The params-file upload: a file input that measures the file in the browser first.

Panel's ``FileInput`` sends the whole file over the page's websocket as soon as it is
chosen; a file past Bokeh's message limit (20 MB) closes the connection and the page dies
without a word. :class:`ParamsUpload` reads the file's size in the browser and sends only a
file of at most :data:`reach.params_toml.MAX_BYTES`; for a larger one it sends the name and
the size, so that the server shows the one-line refusal the command line gives. The server
checks the size again (a page can be scripted): the bytes go through the same reader
(:func:`explorer.text.params_from_upload`).
"""

from __future__ import annotations

import base64
import binascii

import param
from panel.reactive import ReactiveHTML

from reach.params_toml import MAX_BYTES

__all__ = ["ParamsUpload", "decode_upload"]


class ParamsUpload(ReactiveHTML):
    """A ``.toml`` file input that measures the file before it sends it.

    Attributes
    ----------
    upload : list
        ``[serial, name, size in bytes, content in base64]``, set when a file is chosen;
        the content is empty when the file is larger than ``max_bytes``.
    max_bytes : int
        The largest file sent to the server (bytes).
    """

    upload = param.List(default=[], doc="[serial, name, size in bytes, content in base64]")
    max_bytes = param.Integer(default=MAX_BYTES, doc="largest file sent to the server")

    _template = ('<input id="input" type="file" accept=".toml" '
                 'onchange="${script(\'chosen\')}"></input>')

    _scripts = {
        "chosen": """
            const f = input.files[0];
            if (!f) { return; }
            state.serial = (state.serial || 0) + 1;
            const serial = state.serial;
            if (f.size > data.max_bytes) {
                data.upload = [serial, f.name, f.size, ""];
                input.value = "";
                return;
            }
            const reader = new FileReader();
            reader.onload = () => {
                const text = String(reader.result);
                data.upload = [serial, f.name, f.size, text.slice(text.indexOf(",") + 1)];
                input.value = "";
            };
            reader.readAsDataURL(f);
        """,
    }


def decode_upload(upload: list) -> tuple[str, int, bytes | None]:
    """``(name, size, content)`` of a :class:`ParamsUpload` value; the content is None when
    the browser did not send it (too large) or it is not valid base64.

    Parameters
    ----------
    upload : list
        ``[serial, name, size, base64]``.

    Returns
    -------
    name : str
        The file's name (as the browser gave it; shown escaped).
    size : int
        Its size in bytes, as the browser measured it.
    content : bytes or None
        Its bytes.
    """
    _, name, size, text = upload
    if not text:
        return str(name), int(size), None
    if len(text) > 2 * MAX_BYTES:  # base64 of at most MAX_BYTES, and some room
        return str(name), len(text) * 3 // 4, None
    try:
        return str(name), int(size), base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError):
        return str(name), int(size), None
