"""The README's commands as a new user runs them (issue 34): a fresh venv, a copy of the source tree, the
quick start, watch and hear with the voice of the pip wheel alone, the video extra, one avatar export.

Each command is taken from README.md itself, so the test fails when the README's command fails, when it
changes into something that does not work, or when the page or video it makes is silent."""

from __future__ import annotations

import base64
import os
import re
import shutil
import subprocess
import sys
import wave
from io import BytesIO
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SKIP = shutil.ignore_patterns(".git", "__pycache__", "*.egg-info", "build", "dist", ".pytest_cache", "node_modules",
                              ".hypothesis", ".venv*")


def readme_block(heading: str) -> list[str]:
    """The shell lines of the first ```sh block under ``## heading`` (comments cut off)."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    part = text[text.index(f"## {heading}\n"):]
    block = re.search(r"```sh\n(.*?)```", part, re.S).group(1)
    return [re.sub(r"\s+#.*$", "", line).strip() for line in block.splitlines() if line.strip()]


def run(line: str, cwd: Path, venv: Path, **env) -> subprocess.CompletedProcess:
    environment = {**os.environ, "PATH": f"{venv / 'bin'}{os.pathsep}{os.environ['PATH']}",
                   "VIRTUAL_ENV": str(venv), "PIP_DISABLE_PIP_VERSION_CHECK": "1", **env}
    for name in ("PYTHONPATH", "MOUE_KB", "MOUE_ESPEAK_LIBRARY"):
        environment.pop(name, None)
    environment.update(env)
    return subprocess.run(["bash", "-c", line], cwd=cwd, env=environment, capture_output=True, text=True,
                          timeout=900)


def wav_rms(data: bytes) -> tuple[float, float]:
    """(seconds, RMS of the samples, full scale 1) of a 16-bit mono WAV."""
    with wave.open(BytesIO(data)) as w:
        frames = np.frombuffer(w.readframes(w.getnframes()), dtype="<i2").astype(float) / 32768
        return w.getnframes() / w.getframerate(), float(np.sqrt(np.mean(frames ** 2)))


def test_readme_commands_in_a_fresh_venv(tmp_path):
    src = tmp_path / "moue"
    shutil.copytree(ROOT, src, ignore=SKIP)
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)

    # the quick start: `pip install . && moue animate examples/anger.apml -o anger.fap`
    (quick,) = readme_block("Quick start")
    assert quick.startswith("pip install . && moue animate ")
    p = run(quick, src, venv)
    assert p.returncode == 0, p.stderr[-2000:]
    fap = (src / "anger.fap").read_text().splitlines()
    assert fap[1].split()[2:] == ["25", "62"]                  # 62 frames at 25 fps, the README's example
    site = next((venv / "lib").glob("python3*/site-packages"))
    assert not (site / "PIL").exists() and not (site / "imageio_ffmpeg").exists()   # the core stays light
    assert (site / "espeakng_loader").is_dir()

    # watch and hear, with espeak-ng from the pip wheel (this machine also has the system's: ask for the
    # wheel's, so the test shows what a machine without one gets)
    view, festival, render = readme_block("Watch and hear it")
    assert "--speech espeak" in view and view.startswith("moue view ")
    p = run(view, src, venv, MOUE_ESPEAK_LIBRARY="espeakng-loader")
    assert p.returncode == 0, p.stderr
    assert p.stderr.endswith(", with audio\n"), p.stderr
    page = (src / "anger.html").read_text(encoding="utf-8")
    audio = base64.b64decode(re.search(r'src="data:audio/wav;base64,([^"]*)"', page).group(1))
    seconds, rms = wav_rms(audio)
    assert 1.5 < seconds < 3.0 and rms > 0.02, (seconds, rms)          # a voice, not silence
    silent = run("moue view examples/anger.apml -o silent.html", src, venv)
    assert silent.stderr.endswith("silent (--speech espeak or --speech festival gives it a voice)\n"), silent.stderr

    # without the video extra, render says which extra it needs; the README's line installs it and renders
    p = run("moue render examples/anger.apml -o a.mp4", src, venv)
    assert (p.returncode, p.stderr) == (1, "moue render: IN009 needs Pillow, which is not installed: "
                                           "pip install 'moue[video]'\n")
    assert render.startswith("pip install '.[video]' && moue render ")
    p = run(render, src, venv, MOUE_ESPEAK_LIBRARY="espeakng-loader")
    assert p.returncode == 0, p.stderr[-2000:]
    from moue.player.video import probe
    info = probe(src / "anger.mp4")
    assert info["frames"] > 40 and info["audio"] > 1.5, info           # the video has its sound

    # one avatar export, as the Commands table gives it
    p = run("moue animate examples/anger.apml --format arkit -o anger.arkit.json", src, venv)
    assert p.returncode == 0, p.stderr
    import json
    arkit = json.loads((src / "anger.arkit.json").read_text())
    assert (arkit["frames"], len(arkit["names"]), len(arkit["weights"])) == (62, 52, 62)
    jaw = np.array(arkit["weights"])[:, arkit["names"].index("jawOpen")]
    assert jaw.max() > 0.1                                            # the mouth opens on the vowels
