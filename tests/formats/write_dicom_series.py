#!/usr/bin/python3
"""Writes DICOM series for lwv's tests with pydicom (Debian's python3-pydicom), independently of
the GDCM reader under test, and the same volume as raw beside them.

Usage: write_dicom_series.py OUT_DIR SPEC.json

SPEC: {"stray": true, "series": [{...}, ...]} with, per series (all optional but dims):
  "uid", "description", "dims": [X, Y, Z], "bits": 8|16, "signed": bool, "bits_stored": 12,
  "slope": 1, "intercept": -1024, "pixel_spacing": [row, col], "slice": 2.5,
  "orientation": [6 cosines], "origin": [x, y, z], "reverse": bool (instance numbers and file
  order against the positions), "shuffle": bool (random file names), "drop": [slice indices],
  "tilt_mm": shift per slice within the plane, "jitter": {"index": k, "mm": d},
  "mixed_orientation_at": k, "rle": bool (RLE Lossless transfer syntax), "folder": "sub"
Each series' real values (stored · slope + intercept) are written as OUT_DIR/<uid>.raw
(little-endian, float64) for the test to compare with.
"""
import json
import random
import sys

import numpy as np
import pydicom
from pydicom.dataset import FileDataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, RLELossless, CTImageStorage, generate_uid


def stored_values(spec):
    x_n, y_n, z_n = spec["dims"]
    z, y, x = np.meshgrid(np.arange(z_n), np.arange(y_n), np.arange(x_n), indexing="ij")
    bits = spec.get("bits", 16)
    signed = spec.get("signed", False)
    top = 2 ** spec.get("bits_stored", bits)
    # Two blobs and a ramp: several features, every value of a slice differs from its neighbours'.
    centre = np.array([x_n * 0.3, y_n * 0.4, z_n * 0.5])
    blob = np.exp(-(((x - centre[0]) ** 2 + (y - centre[1]) ** 2 + (z - centre[2]) ** 2) / (0.02 * x_n * x_n + 1)))
    blob2 = np.exp(-(((x - x_n * 0.7) ** 2 + (y - y_n * 0.6) ** 2 + (z - z_n * 0.3) ** 2) / (0.02 * x_n * x_n + 1)))
    v = (blob + 0.8 * blob2) * 0.45 + 0.05 * (x + 2 * y + 3 * z) / (x_n + 2 * y_n + 3 * z_n)
    if signed:  # negative and positive values, in a quarter of the range (room for a rescale)
        values = np.round(v * (top // 4)) - top // 8
        dtype = np.int8 if bits == 8 else np.int16
    else:
        values = np.round(v * (top - 1))
        dtype = np.uint8 if bits == 8 else np.uint16
    return values.astype(dtype)


def slice_dataset(spec, series_uid, study_uid, frame_uid, k, image, position, orientation, instance):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = CTImageStorage
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = FileDataset(None, {}, file_meta=meta, preamble=b"\0" * 128)
    ds.is_little_endian = True
    ds.is_implicit_VR = False
    ds.SOPClassUID = CTImageStorage
    ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
    ds.StudyInstanceUID = study_uid
    ds.SeriesInstanceUID = series_uid
    ds.FrameOfReferenceUID = frame_uid
    ds.Modality = "CT"
    ds.PatientName = "Test^Phantom"
    ds.PatientID = "lwv-test"
    ds.SeriesDescription = spec.get("description", "")
    ds.SeriesNumber = 1
    ds.InstanceNumber = instance
    ds.ImagePositionPatient = [float(p) for p in position]
    ds.ImageOrientationPatient = [float(c) for c in orientation]
    ds.PixelSpacing = spec.get("pixel_spacing", [0.8, 0.7])
    ds.SliceThickness = spec.get("slice", 2.5)
    ds.Rows, ds.Columns = image.shape
    ds.SamplesPerPixel = 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    bits = spec.get("bits", 16)
    ds.BitsAllocated = bits
    ds.BitsStored = spec.get("bits_stored", bits)
    ds.HighBit = ds.BitsStored - 1
    ds.PixelRepresentation = 1 if spec.get("signed", False) else 0
    if "slope" in spec or "intercept" in spec:
        ds.RescaleSlope = spec.get("slope", 1)
        ds.RescaleIntercept = spec.get("intercept", 0)
        ds.RescaleType = "HU"
    ds.PixelData = np.ascontiguousarray(image).tobytes()
    if spec.get("rle"):
        ds.compress(RLELossless)
    return ds


def write_series(out, spec, rng):
    series_uid = spec.get("uid") or generate_uid()
    study_uid, frame_uid = generate_uid(), generate_uid()
    values = stored_values(spec)
    z_n = spec["dims"][2]
    orientation = np.array(spec.get("orientation", [1, 0, 0, 0, 1, 0]), dtype=float)
    normal = np.cross(orientation[:3], orientation[3:])
    origin = np.array(spec.get("origin", [-100.0, -120.0, 40.0]))
    step = spec.get("slice", 2.5)
    folder = out / spec["folder"] if spec.get("folder") else out
    folder.mkdir(parents=True, exist_ok=True)
    drop = set(spec.get("drop", []))
    jitter = spec.get("jitter")
    names = [f"{series_uid[-8:]}_{k:04d}.dcm" for k in range(z_n)]
    if spec.get("shuffle"):
        names = [f"IM{rng.randrange(10**8):08d}" for _ in range(z_n)]
    for k in range(z_n):
        if k in drop:
            continue
        along = k * step + (jitter["mm"] if jitter and jitter["index"] == k else 0.0)
        position = origin + along * normal + k * spec.get("tilt_mm", 0.0) * orientation[3:]
        slice_orientation = orientation
        if "mixed_orientation_at" in spec and k >= spec["mixed_orientation_at"]:
            slice_orientation = np.array([1, 0, 0, 0, 0.995, 0.0998749])
        instance = z_n - k if spec.get("reverse") else k + 1
        name = names[z_n - 1 - k] if spec.get("reverse") else names[k]
        ds = slice_dataset(spec, series_uid, study_uid, frame_uid, k, values[k], position, slice_orientation, instance)
        ds.save_as(str(folder / name), write_like_original=False)
    real = values.astype(np.float64) * spec.get("slope", 1) + spec.get("intercept", 0)
    real.astype("<f8").tofile(str(out / f"{series_uid}.raw"))
    return series_uid


def main():
    import pathlib

    out = pathlib.Path(sys.argv[1])
    spec = json.loads(pathlib.Path(sys.argv[2]).read_text())
    out.mkdir(parents=True, exist_ok=True)
    rng = random.Random(25)
    uids = [write_series(out, s, rng) for s in spec["series"]]
    if spec.get("stray"):
        (out / "README.txt").write_text("not a DICOM file\n")
        (out / "DICOMDIR.bak").write_bytes(b"\0" * 200)
    print(json.dumps({"uids": uids}))


if __name__ == "__main__":
    main()
