#!/usr/bin/python3
"""Seed corpora for the fuzz targets: small cuts of the real files in $CANYON_DATA (when set) and small inputs written
here. Usage: make_corpus.py OUT_DIR; makes OUT_DIR/<target>/ for each target. Every seed stays under ~64 KB, since
libFuzzer's input length follows the largest seed and long inputs make each run slow."""
import os
import random
import struct
import subprocess
import sys

POINTS = 40  # points kept from a real scan
PACKETS = 24  # records kept from a real pcap


def lzf_decompress(src, size):
    out, i = bytearray(), 0
    while len(out) < size:
        ctrl = src[i]
        i += 1
        if ctrl < 32:  # a literal run of ctrl + 1 bytes
            out += src[i:i + ctrl + 1]
            i += ctrl + 1
            continue
        length = ctrl >> 5
        if length == 7:
            length += src[i]
            i += 1
        ref = len(out) - ((ctrl & 0x1F) << 8) - src[i] - 1
        i += 1
        for _ in range(length + 2):
            out.append(out[ref])
            ref += 1
    return bytes(out)


def lzf_literals(data):
    """A valid LZF stream of literal runs only: simple, and lzf_decompress reads it back."""
    return b"".join(bytes([len(data[k:k + 32]) - 1]) + data[k:k + 32] for k in range(0, len(data), 32))


def pcd_header(header_lines, n):
    out = []
    for line in header_lines:
        words = line.split()
        if words and words[0] == "WIDTH" and words[1] != "0":
            line = f"WIDTH {n}"
        elif words and words[0] == "HEIGHT" and words[1] != "0":
            line = "HEIGHT 1"
        elif words and words[0] == "POINTS":
            line = f"POINTS {n}"
        out.append(line)
    return ("\n".join(out) + "\n").encode()


def cut_pcd(path, n=POINTS):
    """The file's header and its first n points, in the file's own encoding."""
    data = open(path, "rb").read()
    lines, at = [], 0
    while True:
        end = data.index(b"\n", at)
        line = data[at:end].decode().rstrip("\r")
        at = end + 1
        lines.append(line)
        if line.startswith("DATA"):
            break
    keys = {l.split()[0]: l.split()[1:] for l in lines if l.strip() and not l.startswith("#")}
    sizes = [int(s) for s in keys["SIZE"]]
    counts = [int(c) for c in keys.get("COUNT", ["1"] * len(sizes))]
    total = int(keys["POINTS"][0])
    n = min(n, total)
    body = data[at:]
    encoding = keys["DATA"][0]
    if encoding == "ascii":
        body = b"\n".join(body.split(b"\n")[:n]) + b"\n"
    elif encoding == "binary":
        body = body[:n * sum(s * c for s, c in zip(sizes, counts))]
    else:
        compressed, uncompressed = struct.unpack("<II", body[:8])
        fields = lzf_decompress(body[8:8 + compressed], uncompressed)
        columns, offset = [], 0
        for s, c in zip(sizes, counts):
            columns.append(fields[offset:offset + n * s * c])
            offset += total * s * c
        raw = b"".join(columns)
        stream = lzf_literals(raw)
        body = struct.pack("<II", len(stream), len(raw)) + stream
    return pcd_header(lines, n) + body


def cut_ply(path, n=POINTS):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    sizes = {"float": 4, "float32": 4, "double": 8, "float64": 8, "uchar": 1, "uint8": 1, "char": 1, "int8": 1,
             "short": 2, "int16": 2, "ushort": 2, "uint16": 2, "int": 4, "int32": 4, "uint": 4, "uint32": 4}
    record = sum(sizes[l.split()[1]] for l in header if l.startswith("property"))
    header = [f"element vertex {n}" if l.startswith("element vertex") else l for l in header]
    body = data[end:]
    body = b"\n".join(body.split(b"\n")[:n]) + b"\n" if "format ascii" in header[1] else body[:n * record]
    return ("\n".join(header) + "\n").encode() + body


def cut_pcap(path, records=PACKETS):
    data = open(path, "rb").read()
    at = 24
    for _ in range(records):
        if at + 16 > len(data):
            break
        at += 16 + struct.unpack("<I", data[at + 8:at + 12])[0]
    return data[:at]


def head_lines(path, n):
    with open(path, "rb") as f:
        return b"".join(f.readline() for _ in range(n))


def velodyne_pcap(product, period_us, blocks_per_turn, packets=8, dual=False, link=1, vlan=False):
    """A capture of Velodyne data packets turning fast (a rotation in a few packets, so a small seed holds several)."""
    rng = random.Random(product + packets)
    out = [struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, link)]
    step = 36000 // blocks_per_turn
    azimuth, stamp = 0, 1000
    for p in range(packets):
        payload = b""
        for b in range(12):
            if not (dual and b % 2):
                azimuth = (azimuth + step) % 36000
            returns = b"".join(struct.pack("<HB", rng.choice([0, rng.randint(150, 40000)]), rng.randint(0, 255))
                               for _ in range(32))
            payload += b"\xff\xee" + struct.pack("<H", azimuth) + returns
        payload += struct.pack("<IBB", stamp, 0x39 if dual else 0x37, product)
        stamp += period_us
        udp = struct.pack(">HHHH", 2368, 2368, 8 + len(payload), 0) + payload
        ip = struct.pack(">BBHHHBBH4s4s", 0x45, 0, 20 + len(udp), p, 0, 64, 17, 0, bytes([192, 168, 1, 201]),
                         bytes([255, 255, 255, 255])) + udp
        if link == 113:  # Linux cooked capture
            frame = struct.pack(">HHH8sH", 0, 1, 6, b"\0" * 8, 0x0800) + ip
        else:
            tag = struct.pack(">HH", 0x8100, 7) if vlan else b""
            frame = b"\xff" * 6 + b"\x60\x76\x88\x00\x00\x00" + tag + struct.pack(">H", 0x0800) + ip
        out.append(struct.pack("<IIII", 1700000000, p * period_us, len(frame), len(frame)) + frame)
    return b"".join(out)


def cdr_pointcloud2(n, sec):
    """sensor_msgs/msg/PointCloud2 in little-endian CDR: x y z intensity F4, ring U2 at 16, time F4 at 18."""
    out = bytearray()

    def put(fmt, *v):
        while len(out) % struct.calcsize(fmt[-1]):  # CDR aligns each number to its size
            out.append(0)
        out.extend(struct.pack("<" + fmt, *v))

    def text(t):
        put("I", len(t) + 1)
        out.extend(t.encode() + b"\0")

    put("iI", sec, 5000)
    text("velodyne")
    put("II", 1, n)
    fields = [("x", 0, 7), ("y", 4, 7), ("z", 8, 7), ("intensity", 12, 7), ("ring", 16, 4), ("time", 18, 7)]
    put("I", len(fields))
    for name, offset, datatype in fields:
        text(name)
        put("I", offset)
        put("B", datatype)
        put("I", 1)
    put("B", 0)
    put("II", 22, 22 * n)
    data = b"".join(struct.pack("<ffffHf", k + 1.0, 2.0 * k, -0.5 * k, k % 100, k % 32, k * 1e-5) for k in range(n))
    put("I", len(data))
    out.extend(data)
    put("B", 1)
    return b"\x00\x01\x00\x00" + bytes(out)


def mcap(chunked):
    """An MCAP file of two PointCloud2 messages, in one uncompressed chunk or in the data section, no summary."""
    def record(op, content):
        return bytes([op]) + struct.pack("<Q", len(content)) + content

    def text(t):
        return struct.pack("<I", len(t)) + t

    magic = b"\x89MCAP0\r\n"
    schema = record(0x03, struct.pack("<H", 1) + text(b"sensor_msgs/msg/PointCloud2") + text(b"ros2msg") + text(b""))
    channel = record(0x04, struct.pack("<HH", 1, 1) + text(b"/points") + text(b"cdr") + struct.pack("<I", 0))
    messages = b"".join(record(0x05, struct.pack("<HIQQ", 1, k, t, t) + cdr_pointcloud2(6, 1700000000 + k))
                        for k, t in enumerate([1700000000 * 10**9, 1700000000 * 10**9 + 10**8]))
    data = schema + channel + messages
    if chunked:
        data = record(0x06, struct.pack("<QQQI", 0, 0, len(data), 0) + text(b"") + struct.pack("<Q", len(data)) + data)
    header = record(0x01, text(b"ros2") + text(b"canyon fuzz"))
    footer = record(0x0F, struct.pack("<I", 0)) + record(0x02, struct.pack("<QQI", 0, 0, 0))
    return magic + header + data + footer + magic


def written_scans():
    pcd_ascii = (b"# written\nVERSION 0.7\nFIELDS x y z intensity ring t _ label\nSIZE 4 4 8 1 2 4 1 1\n"
                 b"TYPE F F F U U U U U\nCOUNT 1 1 1 1 1 1 3 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n"
                 b"1 2 3 10 0 100 0 0 0 1\n-1.5 2e3 nan 255 31 200 0 0 0 2\n0 0 0 0 5 0 0 0 0 3\n")
    xyz = [(1.0, 2.0, 3.0), (4.0, -5.0, 6.5), (0.0, 0.0, 0.0), (float("inf"), 1.0, 2.0)]
    binary = b"".join(struct.pack("<fffd", *p, 1.7e9 + k * 0.01) for k, p in enumerate(xyz))
    pcd_binary = (b"VERSION 0.7\nFIELDS x y z time_stamp\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                  b"WIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA binary\n") + binary
    columns = b"".join(struct.pack("<4f", *[p[a] for p in xyz]) for a in range(3)) + struct.pack("<4h", 1, -2, 3, 4)
    stream = lzf_literals(columns)
    pcd_compressed = (b"FIELDS x y z moving\nSIZE 4 4 4 2\nTYPE F F F I\nWIDTH 4\nHEIGHT 1\nPOINTS 4\n"
                      b"DATA binary_compressed\n") + struct.pack("<II", len(stream), len(columns)) + stream
    ply_ascii = (b"ply\nformat ascii 1.0\ncomment written\nelement vertex 2\nproperty float x\nproperty float y\n"
                 b"property float z\nproperty uchar intensity\nelement face 1\nproperty list uchar int vertex_indices\n"
                 b"end_header\n1 2 3 4\n5 6 7 8\n3 0 1 1\n")
    ply_big = (b"ply\nformat binary_big_endian 1.0\nelement camera 1\nproperty int id\nelement vertex 2\n"
               b"property double x\nproperty double y\nproperty double z\nproperty ushort ring\nend_header\n"
               + struct.pack(">i", 7) + struct.pack(">dddH", 1, 2, 3, 4) + struct.pack(">dddH", -1, 0.5, 1e300, 5))
    ply_little = (b"ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float32 x\nproperty float32 y\n"
                  b"property float32 z\nproperty int8 label\nend_header\n" + struct.pack("<fffbfffb", 1, 2, 3, 4, 5, 6, 7, 8))
    kitti = b"".join(struct.pack("<4f", *p, 0.5) for p in xyz)
    return {"fuzz_pcd": [pcd_ascii, pcd_binary, pcd_compressed], "fuzz_ply": [ply_ascii, ply_big, ply_little],
            "fuzz_kitti_bin": [kitti]}


def written_text():
    kitti = b"1 0 0 0 0 1 0 0 0 0 1 0\n# a comment\n0.99 0.01 0 1.5 -0.01 0.99 0 2 0 0 1 -3\n"
    tum = b"# timestamp tx ty tz qx qy qz qw\n1305031102.175304 1.3405 0.6266 1.6575 0.6574 0.6126 -0.2949 -0.3248\n" \
          b"1305031102.211214 1.3303 0.6256 1.6464 0.6579 0.6161 -0.2932 -0.3189\n"
    calib = b"P0: 7.1e2 0 6.0e2 0 0 7.1e2 1.8e2 0 0 0 1 0\nTr: 0 -1 0 0 0 0 -1 0 1 0 0 -0.3\n"
    matrix = b"1 0 0 0.5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n"
    config = (b'{"method": "ndt-omp", "downsample": {"leaf": 0.5, "min_range": 1, "max_range": 80},'
              b' "covariance": {"k": 20, "regularization": "min_eigenvalue"}, "voxel_resolution": 2,'
              b' "neighbor_voxels": 7, "max_correspondence_distance": 1.5, "robust_kernel": {"type": "huber", "scale": 0.1},'
              b' "solver": {"max_iterations": 30, "levenberg_marquardt": true, "initial_lambda": 1e-4,'
              b' "max_inner_iterations": 5, "rotation_epsilon": 1e-5, "translation_epsilon": 1e-4},'
              b' "ndt": {"search": "direct7", "outlier_ratio": 0.55, "step_size": 0.1, "transformation_epsilon": 0.01,'
              b' "max_iterations": 35, "pcl_convergence": false, "min_points_per_voxel": 6, "eigenvalue_ratio": 0.001},'
              b' "deskew": true, "scan_to_model": true, "keyframes": {"translation": 2, "rotation_deg": 15, "window": 10},'
              b' "loam": {"fixed": true, "lidar": "vlp16", "startup_frames": 2, "deskew": false,'
              b' "floam_map_resolution": 0.4}}')
    return {"fuzz_trajectory": [kitti, tum, calib, matrix],
            "fuzz_times_txt": [b"0\n0.1\n0.2\n", b"1700000000.05\n1700000000.15\n  1700000000.25  \n\n"],
            "fuzz_config": [config, b'{"parameters": {"method": "gicp", "deskew": false}}', b"{}"]}


def written_pcaps():
    return [velodyne_pcap(0x21, 553, 30), velodyne_pcap(0x22, 1327, 30, link=113),
            velodyne_pcap(0x28, 664, 24, dual=True, vlan=True), velodyne_pcap(0x21, 553, 200, packets=4)]


def real_seeds(data):
    seeds = {}

    def add(target, name, make):
        if os.path.exists(os.path.join(data, name)):
            seeds.setdefault(target, []).append(make(os.path.join(data, name)))

    for pcd in ["pcl_written/vlp16_ascii.pcd", "pcl_written/vlp16_binary_compressed.pcd",
                "pcl_written/hdl32_binary_compressed.pcd", "fast_gicp_pair/251370668.pcd",
                "nebula_sensor_frames/vlp16_5frames/1673400472138016708.pcd"]:
        add("fuzz_pcd", pcd, cut_pcd)
    add("fuzz_ply", "small_gicp_pair/source.ply", cut_ply)
    add("fuzz_kitti_bin", "kitti_hdl64_seq8/velodyne/000000.bin", lambda p: open(p, "rb").read(16 * POINTS))
    for name in ["hdl32_example.pcap", "velodyne_vlp16.pcap", "velodyne_vlp32.pcap"]:
        add("fuzz_velodyne_pcap", "velodyne_ouster_pcaps/" + name, cut_pcap)
    # Their first 16 KB: the header, schema and channel records and the start of a (zstd) chunk.
    for name in ["hdl32_pcap_1scan_zstd.mcap", "hdl32_pcap_2scans.mcap"]:
        add("fuzz_mcap", "ros2_bags/" + name, lambda p: open(p, "rb").read(1 << 14))
    for name in ["KITTI_00_gt.txt", "KITTI_00_ORB.txt", "fr2_desk_groundtruth.txt", "fr2_desk_ORB.txt"]:
        add("fuzz_trajectory", "evo_trajectories/" + name, lambda p: head_lines(p, 6))
    add("fuzz_trajectory", "evo_trajectories/KITTI_00_calib_Tr.txt", lambda p: open(p, "rb").read())
    add("fuzz_trajectory", "fast_gicp_pair/relative.txt", lambda p: open(p, "rb").read())
    add("fuzz_times_txt", "evo_trajectories/KITTI_00_gt_times.txt", lambda p: head_lines(p, 3))
    return seeds


def write_bags(out, data):
    """Debian's rosbag library writes the bags: the test fixtures' layouts, and the real bag's layout cut small."""
    here = os.path.dirname(os.path.abspath(__file__))
    subprocess.run(["/usr/bin/python3", os.path.join(here, "..", "io", "fixtures", "make_ros1_bags.py"), out], check=True)
    real = os.path.join(data, "velodyne_reference/bags/hdl32_pcap_lz4.bag") if data else ""
    if not os.path.exists(real):
        return
    import rosbag
    with rosbag.Bag(real) as bag:
        messages = [(topic, msg, t) for k, (topic, msg, t) in zip(range(2), bag.read_messages())]
    for topic, msg, t in messages:
        msg.width, msg.height = POINTS // 2, 1
        msg.row_step = msg.width * msg.point_step
        msg.data = msg.data[:msg.row_step]
    for compression in ["none", "lz4", "bz2"]:
        # A chunk per message, so that a cut after the first chunk keeps a message (read without the index).
        with rosbag.Bag(os.path.join(out, f"real_layout_{compression}.bag"), "w", compression=compression,
                        chunk_threshold=1) as bag:
            for topic, msg, t in messages:
                bag.write(topic, msg, t)
    whole = open(os.path.join(out, "real_layout_lz4.bag"), "rb").read()
    open(os.path.join(out, "cut_after_first_chunk.bag"), "wb").write(whole[:first_chunk_end(whole) + 40])


def first_chunk_end(bag):
    at = 13  # after "#ROSBAG V2.0\n"
    while True:
        header_size = struct.unpack("<I", bag[at:at + 4])[0]
        header = bag[at + 4:at + 4 + header_size]
        data_size = struct.unpack("<I", bag[at + 4 + header_size:at + 8 + header_size])[0]
        at += 8 + header_size + data_size
        if b"op=\x05" in header:
            return at


def main(out):
    data = os.environ.get("CANYON_DATA", "")
    seeds = {}
    for source in [written_scans(), written_text(), {"fuzz_velodyne_pcap": written_pcaps()},
                   {"fuzz_mcap": [mcap(chunked=True), mcap(chunked=False)]},
                   real_seeds(data) if data else {}]:
        for target, inputs in source.items():
            seeds.setdefault(target, []).extend(inputs)
    for target, inputs in seeds.items():
        os.makedirs(os.path.join(out, target), exist_ok=True)
        for k, seed in enumerate(inputs):
            open(os.path.join(out, target, f"seed_{k}"), "wb").write(seed)
    os.makedirs(os.path.join(out, "fuzz_ros1_bag"), exist_ok=True)
    write_bags(os.path.join(out, "fuzz_ros1_bag"), data)


if __name__ == "__main__":
    main(sys.argv[1])
