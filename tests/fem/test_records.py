"""The fields of a finite-element record, packed and read back (softgrasp.fem.records)."""

import numpy as np

from softgrasp.fem import records


def test_fields_come_back_as_they_were_stored():
    rng = np.random.default_rng(0)
    fields = [{"pressure": 5e3 * (i + 1), "points": rng.random((7, 2)), "von_mises": rng.random(12) * 1e5}
              for i in range(3)]
    z = records.field_arrays(fields)
    assert z["n_fields"] == 3 and z["von_mises_0"].dtype == np.float32
    back = records.fields_of(z)
    for a, b in zip(fields, back):
        assert b["pressure"] == a["pressure"]
        assert np.array_equal(b["points"], a["points"])  # 2D positions are stored as they are (float64)
        assert np.array_equal(b["von_mises"], a["von_mises"].astype(np.float32).astype(float))
    z32 = records.field_arrays(fields, np.float32)  # the 3D check's positions: float32
    assert z32["points_1"].dtype == np.float32
    assert np.allclose(records.fields_of(z32)[1]["points"], fields[1]["points"], rtol=1e-7)


def test_no_fields_is_an_empty_list():
    assert records.fields_of(records.field_arrays([])) == []
