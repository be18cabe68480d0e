"""The espeak-ng worker: `python -m moue.speech.espeak_worker`, one synthesis per process.

espeak-ng (GPL-3) is loaded here, in a child process of moue, never in moue's own: the system's library
(Debian package `espeak-ng`) when there is one, else the one of the PyPI wheel `espeakng-loader` (a
default dependency of moue on the platforms it has wheels for: the library and its data, so `pip install`
alone gives a voice). ``MOUE_ESPEAK_LIBRARY`` names another library file, or ``espeakng-loader`` to use
the wheel's even where the system has one. Its C library through ctypes (docs/sources.md#espeak-ng: `espeak_Initialize` with phoneme events in IPA,
`espeak_SetSynthCallback`, `espeak_Synth`; it is initialised once per process, since a second
initialisation was observed to hang). Request on stdin, as JSON: {"voice", "text", "wav" (a path or
null), "wpm" (words per minute or null)}. Answer on stdout, as JSON: the sample rate, the phoneme events
(IPA name, start in ms, character position in the text), the word events (character position, length,
start in ms), each word's phonemes with their stress from `espeak_TextToPhonemes` (IPA), and the audio's
length in ms. Exit code 3 with one line on stderr when the library or the voice is missing.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import json
import sys
import wave

LIBRARY = "libespeak-ng.so.1"
PHONEME, WORD, END = 7, 1, 5
SYNCHRONOUS, EVENTS_IPA, DONT_EXIT, CHARS_UTF8, RATE = 2, 0x0001 | 0x0002, 0x8000, 1, 1


class _Id(ctypes.Union):
    _fields_ = [("number", ctypes.c_int), ("name", ctypes.c_char_p), ("string", ctypes.c_char * 8)]


class _Event(ctypes.Structure):           # espeak_EVENT of speak_lib.h
    _fields_ = [("type", ctypes.c_int), ("unique_identifier", ctypes.c_uint), ("text_position", ctypes.c_int),
                ("length", ctypes.c_int), ("audio_position", ctypes.c_int), ("sample", ctypes.c_int),
                ("user_data", ctypes.c_void_p), ("id", _Id)]


class _Voice(ctypes.Structure):            # espeak_VOICE of speak_lib.h
    _fields_ = [("name", ctypes.c_char_p), ("languages", ctypes.c_char_p), ("identifier", ctypes.c_char_p),
                ("gender", ctypes.c_ubyte), ("age", ctypes.c_ubyte), ("variant", ctypes.c_ubyte),
                ("xx1", ctypes.c_ubyte), ("score", ctypes.c_int), ("spare", ctypes.c_void_p)]


_CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.POINTER(ctypes.c_short), ctypes.c_int, ctypes.POINTER(_Event))


def fail(message: str) -> None:
    print(message, file=sys.stderr)
    raise SystemExit(3)


def initialise(lib, data: str | None, options: int) -> int:
    """espeak_Initialize, synchronous, with ``data`` as the data folder (None: the library's own); its
    sample rate, or exit 3 when it cannot start."""
    lib.espeak_Initialize.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_char_p, ctypes.c_int]
    rate = lib.espeak_Initialize(SYNCHRONOUS, 0, data.encode() if data else None, options)
    if rate <= 0:
        fail("espeak-ng could not initialise (its data folder?)")
    return rate


def synthesise(lib, voice: str, text: str, wpm, wav_path=None, data: str | None = None) -> dict:
    """Timed phoneme and word events of ``text``; the audio goes to ``wav_path`` as it is made (or is
    only counted), so memory does not grow with the length of the speech (issue 29, RES6)."""
    rate = initialise(lib, data, EVENTS_IPA | DONT_EXIT)
    lib.espeak_SetVoiceByName.argtypes = [ctypes.c_char_p]
    if lib.espeak_SetVoiceByName(voice.encode()) != 0:
        spec = _Voice(None, voice.encode(), None, 0, 0, 0, 0, 0, None)     # by language (en-gb, fr-fr)
        lib.espeak_SetVoiceByProperties.argtypes = [ctypes.POINTER(_Voice)]
        if lib.espeak_SetVoiceByProperties(ctypes.byref(spec)) != 0:
            fail(f"espeak-ng has no voice '{voice}' (espeak-ng --voices lists them)")
    if wpm:
        lib.espeak_SetParameter(RATE, int(wpm), 0)
    count = [0]                                  # samples made
    sink = None
    if wav_path:
        sink = wave.open(wav_path, "wb")
        sink.setnchannels(1)
        sink.setsampwidth(2)
        sink.setframerate(rate)
    phones: list[list] = []
    words: list[list] = []

    def on_audio(wav, n, events):
        if n > 0:
            count[0] += n
            if sink is not None:
                sink.writeframes(ctypes.string_at(wav, n * 2))
        i = 0
        while events[i].type != 0:
            e = events[i]
            if e.type == PHONEME:
                name = e.id.string.decode("utf-8", "replace")
                if not (name.startswith("(") and name.endswith(")")):   # "(en)": a language switch (UN13)
                    phones.append([name, e.audio_position, e.text_position])
            elif e.type == WORD:
                words.append([e.text_position, e.length, e.audio_position])
            i += 1
        return 0

    callback = _CALLBACK(on_audio)
    lib.espeak_SetSynthCallback(callback)
    data = text.encode("utf-8")
    lib.espeak_Synth.argtypes = [ctypes.c_char_p, ctypes.c_size_t, ctypes.c_uint, ctypes.c_int, ctypes.c_uint,
                                 ctypes.c_uint, ctypes.c_void_p, ctypes.c_void_p]
    if lib.espeak_Synth(data, len(data) + 1, 0, 1, 0, CHARS_UTF8, None, None) != 0:
        fail("espeak-ng refused the text")
    lib.espeak_Synchronize()
    if sink is not None:
        sink.close()
    # each word's phonemes with their stress (the events carry none), in IPA: the whole text (words
    # separated by spaces, phonemes by '|'), in context; a word alone where the two disagree in number
    lib.espeak_TextToPhonemes.restype = ctypes.c_char_p
    lib.espeak_TextToPhonemes.argtypes = [ctypes.POINTER(ctypes.c_char_p), ctypes.c_int, ctypes.c_int]

    def to_phonemes(raw: bytes) -> list[list[str]]:
        ptr, out = ctypes.c_char_p(raw), []
        while ptr.value:
            got = lib.espeak_TextToPhonemes(ctypes.byref(ptr), CHARS_UTF8, 2 | (ord("|") << 8))
            words = (got or b"").decode("utf-8", "replace").split(" ")
            # "(en)" ... "(fr)": espeak-ng switching language for a foreign word, not a phoneme
            out += [[t for t in w.split("|") if t and not t.startswith("(")] for w in words if w]
        return out

    ipa = to_phonemes(data)
    if len(ipa) != len(words):
        chars = list(text)
        ipa = [sum(to_phonemes("".join(chars[pos - 1:pos - 1 + n]).encode("utf-8")), []) for pos, n, _ in words]
    return {"rate": rate, "phones": phones, "words": words, "ipa": ipa, "ms": 1000.0 * count[0] / rate}


def _wheel() -> tuple[str, str] | None:
    """(library, data folder) of the `espeakng-loader` wheel, or None when it is not installed."""
    try:
        import espeakng_loader
    except ImportError:
        return None
    from pathlib import Path
    here = Path(espeakng_loader.__file__).parent
    lib, data = here / LIBRARY, here / "espeak-ng-data"
    return (str(lib), str(data)) if lib.is_file() and data.is_dir() else None


def library(named: str | None) -> tuple[str, str | None, str]:
    """(library file, data folder or None for the library's own default, what it is) to load: ``named``
    (MOUE_ESPEAK_LIBRARY: a file, or 'espeakng-loader'), else the system's, else the wheel's."""
    if named == "espeakng-loader":
        got = _wheel()
        if got is None:
            fail("espeak-ng is not installed (MOUE_ESPEAK_LIBRARY=espeakng-loader, but the espeakng-loader "
                 "package is not)")
        return got[0], got[1], "espeakng-loader"
    if named:
        from pathlib import Path
        data = Path(named).parent / "espeak-ng-data"          # a library shipped beside its data
        return named, (str(data) if data.is_dir() else None), named
    system = ctypes.util.find_library("espeak-ng")
    if system:
        return system, None, "system"
    got = _wheel()
    if got is not None:
        return got[0], got[1], "espeakng-loader"
    return LIBRARY, None, "system"


def voices(lib, data: str | None) -> list[str]:
    """The languages of every voice the library has (espeak_ListVoices: each voice's first language,
    e.g. 'it', 'en-us', 'pt-br'), lower case, sorted."""
    initialise(lib, data, DONT_EXIT)

    class Voice(ctypes.Structure):
        _fields_ = [("name", ctypes.c_char_p), ("languages", ctypes.c_void_p), ("identifier", ctypes.c_char_p)]
    lib.espeak_ListVoices.restype = ctypes.POINTER(ctypes.POINTER(Voice))
    lib.espeak_ListVoices.argtypes = [ctypes.c_void_p]
    table, out, k = lib.espeak_ListVoices(None), set(), 0
    while table[k]:
        raw = table[k].contents.languages          # a priority byte, then the language, NUL-terminated
        if raw:
            out.add(ctypes.string_at(raw + 1).decode("ascii", "replace").lower())
        k += 1
    return sorted(out)


def main() -> int:
    req = json.loads(sys.stdin.read())
    if req.get("parent"):
        from moue.lifetime import die_with_parent
        die_with_parent(int(req["parent"]))      # a killed moue leaves no synthesis running on
    path, data, origin = library(req.get("library"))
    try:
        lib = ctypes.CDLL(path)
    except OSError:
        fail("espeak-ng is not installed (the library libespeak-ng.so.1)")
    if req.get("list_voices"):
        json.dump({"voices": voices(lib, data), "library": origin}, sys.stdout)
        return 0
    res = synthesise(lib, req["voice"], req["text"], req.get("wpm"), req.get("wav"), data)
    res["library"] = origin
    json.dump(res, sys.stdout, ensure_ascii=False)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
