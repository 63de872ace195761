"""Fixtures of the segmentation tool tests: tiny hand-made dataset folders.

Run: .venv/bin/python -m pytest test/training   (after scripts/setup_training.sh)
"""

import pytest

from seg_fixtures import write_dataset


@pytest.fixture
def tiny_dataset(tmp_path):
    return write_dataset(str(tmp_path / "tiny"))
