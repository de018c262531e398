"""Picking IDs as colours (section 10.3), in numpy: every 24-bit ID round-trips."""

from __future__ import annotations

import numpy as np
import pytest

from sintesis.errors import ParameterError
from sintesis.render.picking import MAX_ID, decode_ids, encode_ids


def test_encode_decode_round_trip_every_24_bit_id():
    ids = np.arange(MAX_ID + 1, dtype=np.uint32)
    rgb = encode_ids(ids)
    # Independent oracle: the colour is the ID's three low bytes, little-endian.
    np.testing.assert_array_equal(rgb, ids.view(np.uint8).reshape(-1, 4)[:, :3])
    np.testing.assert_array_equal(decode_ids(rgb), ids)
    rgba = np.concatenate([rgb[:1000], np.full((1000, 1), 255, np.uint8)], axis=1)
    np.testing.assert_array_equal(decode_ids(rgba), ids[:1000])


def test_ids_beyond_24_bits_are_refused():
    with pytest.raises(ParameterError, match="24 bits"):
        encode_ids([MAX_ID + 1])
    with pytest.raises(ParameterError, match="24 bits"):
        encode_ids([-1])
