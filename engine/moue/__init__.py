"""moue: text tagged with communicative functions (APML) to an expressive MPEG-4 FAP timeline.

The model is the one of Bevacqua & Pelachaud (2004), "Expressive audio-visual speech" / the AISB'04
paper on expressivity in the Greta agent: facial expressions with onset/apex/offset and intensity
(§3-5) and emotional lip shapes from measured Italian visemes, coarticulation and correlation rules
(§6-8). All linguistic knowledge lives in a YAML knowledge base; this package is the interpreter.
"""

__version__ = "0.1.0"


def animate(input=None, **options):
    """Animate an APML document, a .txt file, ``text=`` or ``timing=``: see moue.api (docs/batch.md)."""
    from moue.api import animate as _animate
    return _animate(input, **options)


def load_kb(path=None, lang=None):
    """The knowledge base a command would use (or the one at ``path``): see moue.api."""
    from moue.api import load_kb as _load_kb
    return _load_kb(path, lang)
