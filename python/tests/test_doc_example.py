# SPDX-License-Identifier: Apache-2.0
# The example of doc/python.md runs as it is written, from a folder that looks like the
# repository's root (samples/data/), and writes what it says.
import os
import re

import pytest

from conftest import SOURCE_DIR


def test_doc_example_runs(work):
    pytest.importorskip("cv2")
    text = (SOURCE_DIR / "doc" / "python.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    (work / "samples").mkdir()
    os.symlink(SOURCE_DIR / "samples" / "data", work / "samples" / "data")
    cwd = os.getcwd()
    os.chdir(work)
    try:
        exec(compile(code, "doc/python.md", "exec"), {})
    finally:
        os.chdir(cwd)
    for name in ("calibration.yaml", "overlay.png", "perspective.png"):
        assert (work / name).stat().st_size > 0
