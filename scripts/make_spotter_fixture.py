#!/usr/bin/python3
"""Writes tests/fixtures/spotter/displacement.csv: a Spotter-style displacement export (header
'# year,month,day,hour,min,sec,msec, x (m), y(m), z(m)', x east, y north, z up, 2.5 Hz) of a
synthetic bimodal sea: swell of Hs 0.8 m at 0.08 Hz from 250 deg and wind sea of Hs 0.5 m at
0.22 Hz from 20 deg, 40 components each, deep water, linear. The orbit's displacement along
the propagation (towards = from + 180) is -A sin(phase) where the elevation is A cos(phase),
phase = eps - w t (docs/spectral.md). Deterministic (seeded). Run: /usr/bin/python3 scripts/make_spotter_fixture.py
"""
import datetime
import os

import numpy as np

from make_buoy_fixtures import sea

RATE_HZ = 2.5
DURATION_S = 640.0
START = datetime.datetime(2023, 1, 5, 12, 0, 0, tzinfo=datetime.timezone.utc)
SEAS = [  # (peak Hz, from deg, Hs m)
    (0.08, 250.0, 0.8),
    (0.22, 20.0, 0.5),
]


def main():
    rng = np.random.default_rng(2023)
    t = np.arange(int(DURATION_S * RATE_HZ)) / RATE_HZ
    z, north, east = sea(rng, t, SEAS)  # the buoy fixtures' linear sea, the same draws
    out = os.path.join(os.path.dirname(__file__), "..", "tests", "fixtures", "spotter", "displacement.csv")
    with open(out, "w") as f:
        f.write("# year,month,day,hour,min,sec,msec, x (m), y(m), z(m)\n")
        for k in range(len(t)):
            when = START + datetime.timedelta(milliseconds=400 * k)
            f.write(f"{when.year},{when.month},{when.day},{when.hour},{when.minute},{when.second},{when.microsecond // 1000},"
                    f" {east[k]:.4f}, {north[k]:.4f}, {z[k]:.4f}\n")


if __name__ == "__main__":
    main()
