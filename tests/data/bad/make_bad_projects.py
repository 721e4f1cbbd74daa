#!/usr/bin/env python3
"""Writes the broken project files of tests/data/bad/ and, next to each, the exact error
`underglass-cli validate` must give (FILE stands for the path it was given).

Each expected message is written here from what the damage is, independently of the
loader, so the test fails when the loader reports something else.

usage: make_bad_projects.py UNDERGLASS_CLI OUT_DIR
"""
import os, shutil, sqlite3, struct, subprocess, sys, tempfile

cli, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
tmp = tempfile.mkdtemp()
good = os.path.join(tmp, "good.ugproj")
subprocess.run([cli, "new", good, "--size", "64x64", "--mm", "20x20", "--frames", "2", "--layers", "1",
                "--fill", "--seed", "3"], check=True, stderr=subprocess.DEVNULL)
ZSTD_BOUND = 16384 + (16384 >> 8) + ((128 * 1024 - 16384) >> 11)


def copy(name):
    path = os.path.join(out, name + ".ugproj")
    shutil.copy(good, path)
    return path


def expect(name, message):
    with open(os.path.join(out, name + ".expected"), "w") as f:
        f.write(message + "\n")


def unzstd(data):
    return subprocess.run(["zstd", "-d", "-c", "-q"], input=data, capture_output=True, check=True).stdout


def zstd(data, declare_size=True):
    args = ["zstd", "-c", "-q"] + ([f"--stream-size={len(data)}"] if declare_size else [])
    return subprocess.run(args, input=data, capture_output=True, check=True).stdout


def grid_keys(db, grid_id):
    (blob,) = db.execute("SELECT planes FROM grids WHERE id=?", (grid_id,)).fetchone()
    raw = unzstd(blob)
    return [raw[i:i + 16] for i in range(0, len(raw), 16)]


def first_user(db, key):
    """The first canvas, in the loader's order, whose grid holds the plane `key`."""
    for frame_id, layer_id, grid_id in db.execute("SELECT frame_id, layer_id, grid_id FROM canvases ORDER BY frame_id, layer_id"):
        if key in grid_keys(db, grid_id):
            return frame_id, layer_id, grid_id
    raise SystemExit("plane not used")


def place(db, key):
    """Where the loader says a damaged plane is: the shot, frame (1-based, in the shot's order),
    layer, tile and channel of the first canvas holding it."""
    frame_id, layer_id, grid_id = first_user(db, key)
    (shot_id,) = db.execute("SELECT shot_id FROM frames WHERE id=?", (frame_id,)).fetchone()
    (shot,) = db.execute("SELECT name FROM shots WHERE id=?", (shot_id,)).fetchone()
    frames = [f for (f,) in db.execute("SELECT id FROM frames WHERE shot_id=? ORDER BY ord, id", (shot_id,))]
    (layer,) = db.execute("SELECT name FROM layers WHERE id=?", (layer_id,)).fetchone()
    (width, channels) = db.execute("SELECT width, channels FROM grids WHERE id=?", (grid_id,)).fetchone()
    channels = channels.split(",")
    i = grid_keys(db, grid_id).index(key)
    tile, tiles_x = i // len(channels), (width + 63) // 64
    return (f"shot '{shot}', frame {frames.index(frame_id) + 1}, layer '{layer}', "
            f"tile ({tile % tiles_x}, {tile // tiles_x}), channel '{channels[i % len(channels)]}'")


def some_plane(db):
    # A plane used by exactly one canvas' grid list, the first such in key order.
    return db.execute("SELECT hash FROM planes ORDER BY hash LIMIT 1").fetchone()[0]


# 1. truncated: the first half of a valid file
with open(good, "rb") as f:
    data = f.read()
with open(os.path.join(out, "truncated.ugproj"), "wb") as f:
    f.write(data[: len(data) // 2])
expect("truncated", f"FILE: the file is truncated ({len(data) // 2} of {len(data)} bytes)")

# 2. not an SQLite file at all
with open(os.path.join(out, "not-sqlite.ugproj"), "wb") as f:
    f.write(b"This is a text file that somebody renamed to .ugproj.\n" * 4)
expect("not-sqlite", "FILE: not an Underglass project (not an SQLite database)")

# 3. an SQLite database of another application
p = copy("wrong-application-id")
db = sqlite3.connect(p); db.execute("PRAGMA application_id = 1234"); db.commit(); db.close()
expect("wrong-application-id", "FILE: not an Underglass project (application id 0x000004d2)")

# 4. written by a newer version
p = copy("newer-schema")
db = sqlite3.connect(p); db.execute("PRAGMA user_version = 99"); db.commit(); db.close()
expect("newer-schema", "FILE: written by a newer Underglass (schema 99); this version reads schemas 1 to 3")

# 5. a plane that a grid refers to is missing
p = copy("missing-tile")
db = sqlite3.connect(p)
key = some_plane(db)
frame_id, layer_id, grid_id = first_user(db, key)
db.execute("DELETE FROM planes WHERE hash=?", (key,)); db.commit(); db.close()
expect("missing-tile", f"FILE: plane {key.hex()[:12]} of grid {grid_id} (frame {frame_id}, layer {layer_id}) is missing")

# 6. a plane whose content does not match its hash (another plane's data under its key)
p = copy("wrong-hash")
db = sqlite3.connect(p)
rows = db.execute("SELECT hash, data FROM planes ORDER BY hash LIMIT 2").fetchall()
where = place(db, rows[0][0])
db.execute("UPDATE planes SET data=? WHERE hash=?", (rows[1][1], rows[0][0])); db.commit(); db.close()
expect("wrong-hash", f"FILE: {where}: plane {rows[0][0].hex()[:12]} is damaged (its content does not match its hash)")

# 7. a plane larger than any compressed plane can be
p = copy("oversize-tile")
db = sqlite3.connect(p)
key = some_plane(db)
where = place(db, key)
db.execute("UPDATE planes SET data=? WHERE hash=?", (os.urandom(40000), key)); db.commit(); db.close()
expect("oversize-tile", f"FILE: {where}: plane {key.hex()[:12]} is 40000 bytes compressed, more than the {ZSTD_BOUND} allowed")

# 8. a decompression bomb: 2 KB that would unpack to 64 MB
p = copy("decompression-bomb")
db = sqlite3.connect(p)
key = some_plane(db)
bomb = zstd(bytes(64 * 1024 * 1024))
assert len(bomb) < ZSTD_BOUND
where = place(db, key)
db.execute("UPDATE planes SET data=? WHERE hash=?", (bomb, key)); db.commit(); db.close()
expect("decompression-bomb", f"FILE: {where}: plane {key.hex()[:12]} declares {64 * 1024 * 1024} bytes uncompressed, expected 16384")

# 9. a layer that belongs to a shot that does not exist
p = copy("dangling-reference")
db = sqlite3.connect(p)
(layer_id,) = db.execute("SELECT id FROM layers ORDER BY ord, id LIMIT 1").fetchone()
db.execute("UPDATE layers SET shot_id=999 WHERE id=?", (layer_id,)); db.commit(); db.close()
expect("dangling-reference", f"FILE: layer {layer_id} belongs to shot 999, which does not exist")

# 10. a canvas that refers to a frame that does not exist
p = copy("dangling-canvas")
db = sqlite3.connect(p)
(fid, lid) = db.execute("SELECT frame_id, layer_id FROM canvases ORDER BY frame_id, layer_id LIMIT 1").fetchone()
db.execute("UPDATE canvases SET frame_id=4242 WHERE frame_id=? AND layer_id=?", (fid, lid)); db.commit(); db.close()
expect("dangling-canvas", "FILE: a canvas refers to frame 4242, which does not exist")

# 11. an absurd setting
p = copy("bad-setting")
db = sqlite3.connect(p); db.execute("UPDATE meta SET value=-1 WHERE key='fps'"); db.commit(); db.close()
expect("bad-setting", "FILE: project setting 'fps' is -1, expected 0.001 to 1000")

# 12. a canvas of absurd size (would allocate without bound if believed)
p = copy("huge-canvas")
db = sqlite3.connect(p); db.execute("UPDATE meta SET value=1000000 WHERE key='width'"); db.commit(); db.close()
expect("huge-canvas", "FILE: project setting 'width' is 1000000, expected 1 to 16384")

# 13. a damaged plane list in a grid
p = copy("damaged-grid")
db = sqlite3.connect(p)
(gid, width, height, channels) = db.execute("SELECT id, width, height, channels FROM grids ORDER BY id LIMIT 1").fetchone()
tiles = ((width + 63) // 64) * ((height + 63) // 64)
db.execute("UPDATE grids SET planes=? WHERE id=?", (b"\x00" * 32, gid)); db.commit(); db.close()
expect("damaged-grid", f"FILE: grid {gid} has a damaged plane list (? bytes declared, {tiles * len(channels.split(',')) * 16} expected)")

# 14. a bomb that does not declare its size at all
p = copy("bomb-unknown-size")
db = sqlite3.connect(p)
key = some_plane(db)
where = place(db, key)
db.execute("UPDATE planes SET data=? WHERE hash=?", (zstd(bytes(64 * 1024 * 1024), False), key)); db.commit(); db.close()
expect("bomb-unknown-size", f"FILE: {where}: plane {key.hex()[:12]} declares unknown bytes uncompressed, expected 16384")

# 15-19. values of the wrong type (they used to be read as 0, an empty text or a rounded number)
p = copy("null-pigment-value")
db = sqlite3.connect(p); db.execute("UPDATE palette SET k_r=NULL WHERE idx=4"); db.commit(); db.close()
expect("null-pigment-value", "FILE: table 'palette', row 4: column 'k_r' holds nothing (NULL), expected a number")

p = copy("text-opacity")
db = sqlite3.connect(p)
(lid,) = db.execute("SELECT id FROM layers ORDER BY ord, id LIMIT 1").fetchone()
db.execute("UPDATE layers SET opacity='x' WHERE id=?", (lid,)); db.commit(); db.close()
expect("text-opacity", f"FILE: table 'layers', row {lid}: column 'opacity' holds text, expected a number")

p = copy("fractional-hold")
db = sqlite3.connect(p)
(fid,) = db.execute("SELECT id FROM frames ORDER BY ord, id LIMIT 1").fetchone()
db.execute("UPDATE frames SET hold=1.7 WHERE id=?", (fid,)); db.commit(); db.close()
expect("fractional-hold", f"FILE: table 'frames', row {fid}: column 'hold' holds a fractional number, expected an integer")

p = copy("fractional-width")
db = sqlite3.connect(p); db.execute("UPDATE meta SET value=64.5 WHERE key='width'"); db.commit(); db.close()
expect("fractional-width", "FILE: project setting 'width' is 64.5, expected 1 to 16384")

p = copy("null-name")
db = sqlite3.connect(p); db.execute("UPDATE meta SET value=NULL WHERE key='name'"); db.commit(); db.close()
expect("null-name", "FILE: project setting 'name' is not text")

# 20-21. a grid's channel list with a channel twice (its second list of planes overwrote the
# first) or without one (its planes read as empty)
p = copy("duplicate-channel")
db = sqlite3.connect(p)
(gid, channels) = db.execute("SELECT id, channels FROM grids ORDER BY id LIMIT 1").fetchone()
db.execute("UPDATE grids SET channels=? WHERE id=?", (channels.replace("velocity.u", "water"), gid)); db.commit(); db.close()
expect("duplicate-channel", f"FILE: grid {gid} lists channel 'water' twice")

p = copy("missing-channel")
db = sqlite3.connect(p)
(gid, width, height, channels, planes) = db.execute(
    "SELECT id, width, height, channels, planes FROM grids ORDER BY id LIMIT 1").fetchone()
names = channels.split(",")
drop = names.index("deposited.0")
keys = unzstd(planes)
row = 16 * len(names)
kept = b"".join(keys[i:i + row][:16 * drop] + keys[i:i + row][16 * (drop + 1):] for i in range(0, len(keys), row))
db.execute("UPDATE grids SET channels=?, planes=? WHERE id=?",
           (",".join(n for n in names if n != "deposited.0"), zstd(kept), gid)); db.commit(); db.close()
expect("missing-channel", f"FILE: grid {gid} lacks channel 'deposited.0'")

shutil.rmtree(tmp)
