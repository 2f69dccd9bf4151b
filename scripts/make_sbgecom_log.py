#!/usr/bin/python3
"""Writes a synthetic sbgECom binary log (docs/formats.md, configs/formats/sbgecom-binary.json) of
any length, for measuring the reader's memory on a day-size file: at 40 Hz, the six class-0
messages IMU_DATA, EKF_EULER, EKF_QUAT, EKF_NAV, MAG, SHIP_MOTION of a hull under way at 1.5 m/s
(heading 30 deg) heaving 0.05 m with a 2.2 s period, rolling and pitching a little. Frames:
0xFF 0x5A | message | class 0 | length u16 LE | payload | CRC-16 (0x8408 reflected, init 0) | 0x33.
Written in blocks of 100,000 time steps (numpy, the CRC one byte column at a time), so the
script's own memory stays small.
Run: /usr/bin/python3 scripts/make_sbgecom_log.py --hours 24 --out /tmp/day.bin
"""
import argparse

import numpy as np

RATE_HZ = 40
BLOCK = 100_000


def crc_table():
    table = np.zeros(256, dtype=np.uint16)
    for byte in range(256):
        crc = byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0x8408 if crc & 1 else crc >> 1
        table[byte] = crc
    return table


TABLE = crc_table()


def frames(message, payload):
    """Frames (n, len + 9) of message id `message` around the payloads (n, len) uint8."""
    n, length = payload.shape
    head = np.zeros((n, 4), dtype=np.uint8)
    head[:, 0], head[:, 1], head[:, 2], head[:, 3] = message, 0, length & 0xFF, length >> 8
    body = np.concatenate([head, payload], axis=1)
    crc = np.zeros(n, dtype=np.uint16)
    for column in range(body.shape[1]):
        crc = (crc >> 8) ^ TABLE[(crc ^ body[:, column]) & 0xFF]
    out = np.zeros((n, length + 9), dtype=np.uint8)
    out[:, 0], out[:, 1] = 0xFF, 0x5A
    out[:, 2:6 + length] = body
    out[:, 6 + length] = crc & 0xFF
    out[:, 7 + length] = crc >> 8
    out[:, 8 + length] = 0x33
    return out


def payload(fields, n):
    """Little-endian payload bytes (n, size) of [(dtype, values or 0)]."""
    dtype = np.dtype([(f"f{i}", kind) for i, (kind, _) in enumerate(fields)])
    record = np.zeros(n, dtype=dtype)
    for i, (_, values) in enumerate(fields):
        record[f"f{i}"] = values
    return record.view(np.uint8).reshape(n, dtype.itemsize)


def block(k0, n):
    k = np.arange(k0, k0 + n)
    us = ((k * 1_000_000) // RATE_HZ + 5_000_000) % (1 << 32)  # the u32 clock wraps every 71.6 min
    t = k / RATE_HZ
    w = 2 * np.pi / 2.2
    heave = 0.05 * np.sin(w * t)
    yaw = np.full(n, np.radians(30.0))
    roll, pitch = 0.02 * np.sin(w * t + 0.3), 0.03 * np.cos(w * t + 0.1)
    f4, f8, u2, u4 = "<f4", "<f8", "<u2", "<u4"
    imu = payload([(u4, us), (u2, 0), (f4, 0.1 * np.sin(w * t)), (f4, 0.05 * np.cos(w * t)), (f4, -9.81 + w * w * heave),
                   (f4, 0.01 * np.cos(w * t)), (f4, -0.01 * np.sin(w * t)), (f4, 0.002), (f4, 20.0)] + [(f4, 0)] * 6, n)
    euler = payload([(u4, us), (f4, roll), (f4, pitch), (f4, yaw), (f4, 0), (f4, 0), (f4, 0), (u4, 0)], n)
    quat = payload([(u4, us), (f4, np.cos(yaw / 2)), (f4, 0), (f4, 0), (f4, np.sin(yaw / 2)), (f4, 0), (f4, 0), (f4, 0), (u4, 0)], n)
    nav = payload([(u4, us), (f4, 1.5 * np.cos(yaw)), (f4, 1.5 * np.sin(yaw)), (f4, -0.05 * w * np.cos(w * t))] + [(f4, 0)] * 3 +
                  [(f8, 48.0), (f8, -4.0), (f8, 12.0 + heave)] + [(f4, 0)] * 4 + [(u4, 0)], n)
    mag = payload([(u4, us), (u2, 0), (f4, np.cos(yaw)), (f4, -np.sin(yaw)), (f4, 0.5)] + [(f4, 0)] * 3, n)
    ship = payload([(u4, us), (u2, 0), (f4, 2.2), (f4, 0), (f4, 0), (f4, heave), (f4, 0), (f4, 0), (f4, -w * w * heave)] + [(f4, 0)] * 3, n)
    return np.concatenate([frames(3, imu), frames(6, euler), frames(7, quat), frames(8, nav), frames(4, mag), frames(9, ship)], axis=1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hours", type=float, required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    steps = int(args.hours * 3600 * RATE_HZ)
    with open(args.out, "wb") as f:
        for k0 in range(0, steps, BLOCK):
            block(k0, min(BLOCK, steps - k0)).tofile(f)


if __name__ == "__main__":
    main()
