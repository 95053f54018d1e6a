"""mot3d.io: KITTI detection frames as `mot3d track` steps them, calibrations, point clouds."""

import os
import struct

import numpy as np
import pytest

import mot3d
from conftest import SHARED


def write_detections(path, lines):
    # frame, type_id, x1, y1, x2, y2, score, h, w, l, x, y, z, rot_y, alpha (camera frame)
    path.write_text("".join(",".join(map(str, l)) + "\n" for l in lines))


def test_frames_include_empty_ones_and_boxes_are_in_the_ground_frame(tmp_path):
    det = tmp_path / "0007.txt"
    write_detections(det, [(1, 2, 10, 20, 30, 40, 0.9, 1.5, 1.6, 3.9, 1.0, 1.7, 10.0, 0.0, 0.0),
                           (4, 1, 11, 21, 31, 41, 0.5, 1.8, 0.6, 0.8, -2.0, 1.6, 20.0, 0.5, 0.0),
                           (4, 3, 12, 22, 32, 42, 0.4, 1.7, 0.6, 1.7, 3.0, 1.6, 30.0, -0.5, 0.0)])
    seq = mot3d.io.read_kitti_detections(str(det), frame_rate=20.0)
    assert seq.name == "0007" and seq.calib is None
    assert [f.frame for f in seq] == [0, 1, 2, 3, 4] and [len(f) for f in seq] == [0, 1, 0, 0, 2]
    assert [f.time for f in seq] == [k / 20.0 for k in range(5)]
    f = seq[1]
    # ground x = camera z, y = -camera x, z = -camera y + h/2; yaw = -ry - pi/2
    assert np.allclose(f.boxes[0], [10.0, -1.0, -1.7 + 0.75, 3.9, 1.6, 1.5, -np.pi / 2])
    assert f.scores.tolist() == [0.9] and f.categories.tolist() == [int(mot3d.Category.Car)]
    assert f.image_boxes.tolist() == [[10, 20, 30, 40]]
    assert seq[4].categories.tolist() == [1, 2]
    only = mot3d.io.read_kitti_detections(det, categories="Cyclist")
    assert [len(x) for x in only] == [0, 0, 0, 0, 1]


def test_folder_needs_a_sequence_and_bad_files_name_the_line(tmp_path):
    with pytest.raises(ValueError, match="`sequence` is required"):
        mot3d.io.read_kitti_detections(str(tmp_path))
    det = tmp_path / "0000.txt"
    det.write_text("0,2,1,2,3,4,0.5,1,1,1,1,1,nan,0,0\n")
    with pytest.raises(mot3d.ParseError, match=r"0000\.txt:1:"):
        mot3d.io.read_kitti_detections(str(det))
    with pytest.raises(TypeError, match="path must be a path"):
        mot3d.io.read_kitti_detections(42)


def test_poses_give_time_and_ego_pose(sim):
    seq = mot3d.io.read_kitti_detections(os.path.join(sim, "detection"), sequence="0000",
                                         poses=os.path.join(sim, "poses"), calib=os.path.join(sim, "calib"))
    with open(os.path.join(sim, "poses", "0000.txt")) as f:
        rows = [list(map(float, l.split())) for l in f if l.strip() and not l.startswith("#")]
    assert len(seq) == len(rows)
    for f, row in zip(seq, rows):
        assert f.frame == int(row[0]) and f.time == row[1] and f.ego_pose.tolist() == row[2:6]
    assert seq.calib.P2.shape == (3, 4) and seq.calib.Tr_velo_cam.shape == (3, 4)


def test_point_clouds_bin_pcd_ply(tmp_path):
    pts = np.array([[1.0, 2.0, 3.0, 0.5], [-1.0, 0.0, 2.5, 0.25], [4.0, 5.0, 6.0, 1.0]], dtype=np.float32)
    pts.tofile(tmp_path / "a.bin")
    header = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
              f"WIDTH {len(pts)}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {len(pts)}\nDATA ascii\n")
    (tmp_path / "a.pcd").write_text(header + "".join(" ".join(map(str, p)) + "\n" for p in pts.tolist()))
    ply = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nproperty float intensity\nend_header\n").encode() + pts.tobytes()
    (tmp_path / "a.ply").write_bytes(ply)
    for name in ["a.bin", "a.pcd", "a.ply"]:
        c = mot3d.io.read_point_cloud(str(tmp_path / name))
        assert c.dtype == np.float32 and c.shape == (3, 4), name
        assert np.array_equal(c, pts), name
    (tmp_path / "bad.bin").write_bytes(struct.pack("<3f", 1, 2, 3))  # not a multiple of 16 bytes
    with pytest.raises(mot3d.ParseError, match=r"bad\.bin"):
        mot3d.io.read_point_cloud(str(tmp_path / "bad.bin"))


def test_real_pcd():
    folder = os.path.join(SHARED, "data", "lidar_pcd", "udacity_data_1")
    if not os.path.isdir(folder):
        pytest.skip(f"real LiDAR frames absent ({folder})")
    first = sorted(f for f in os.listdir(folder) if f.endswith(".pcd"))[0]
    c = mot3d.io.read_point_cloud(os.path.join(folder, first))
    assert c.shape[1] == 4 and c.shape[0] > 100000 and np.isfinite(c).all()


def test_list_sequences_follows_the_dataset_layout(sim, tmp_path):
    assert mot3d.io.list_sequences(os.path.join(sim, "detection")) == ["0000"]
    assert mot3d.io.list_sequences(os.path.join(sim, "detection", "sim_Car", "0000.txt"), "Car") == ["0000"]
    (tmp_path / "x_Car").mkdir()
    for n in ["0003", "0001"]:
        (tmp_path / "x_Car" / f"{n}.txt").write_text("")
    assert mot3d.io.list_sequences(str(tmp_path), "Car") == ["0001", "0003"]
