#!/usr/bin/env python3
"""Writes tests/data/old/: project files as earlier releases wrote them, which must keep opening.

no-dry-volume.ugproj: the grids of Underglass 0.1.0 (schema 2) had no 'paint.volume.dry'
channel (it came later); its dried impasto volume reads as none.

usage: make_old_projects.py UNDERGLASS_CLI OUT_DIR
"""
import os, sqlite3, subprocess, sys, tempfile

cli, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
path = os.path.join(out, "no-dry-volume.ugproj")
if os.path.exists(path):
    os.remove(path)
subprocess.run([cli, "new", path, "--size", "64x64", "--mm", "20x20", "--frames", "2", "--layers", "1",
                "--fill", "--seed", "5"], check=True, stderr=subprocess.DEVNULL)


def unzstd(data):
    return subprocess.run(["zstd", "-d", "-c", "-q"], input=data, capture_output=True, check=True).stdout


def zstd(data):
    return subprocess.run(["zstd", "-c", "-q", f"--stream-size={len(data)}"], input=data, capture_output=True,
                          check=True).stdout


db = sqlite3.connect(path)
for (gid, channels, planes) in db.execute("SELECT id, channels, planes FROM grids").fetchall():
    names = channels.split(",")
    if "paint.volume.dry" not in names:
        continue
    drop = names.index("paint.volume.dry")
    keys = unzstd(planes)
    row = 16 * len(names)
    kept = b"".join(keys[i:i + row][:16 * drop] + keys[i:i + row][16 * (drop + 1):] for i in range(0, len(keys), row))
    db.execute("UPDATE grids SET channels=?, planes=? WHERE id=?",
               (",".join(n for n in names if n != "paint.volume.dry"), zstd(kept), gid))
db.execute("ALTER TABLE shots DROP COLUMN guides")
db.execute("PRAGMA user_version = 2")
db.execute("UPDATE meta SET value='0.1.0' WHERE key='app_version'")
db.commit()
db.execute("VACUUM")
db.close()
