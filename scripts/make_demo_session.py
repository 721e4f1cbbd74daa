#!/usr/bin/env python3
"""Writes resources/demo/demo.ugsession: a bird painted in impasto over a watercolour sky on
glass, then animated over 24 frames purely by pushing paint with fingers (wing beats, and the
whole bird drifting forward), in the spirit of the paper's bird (Van Laerhoven et al., Fig. 7).

The session is generated, not recorded, so that it is exact and reproducible; it uses only the
public session format (docs/session-format.md) and replays through `underglass-cli replay`.
usage: make_demo_session.py OUT.ugsession
"""
import json, math, sys

W_MM, H_MM, CELL = 120.0, 80.0, 0.25
FRAMES = 24
out = []
t = 0  # microseconds
next_id = 1

# Curtis palette indices (resources/pigments/curtis.json)
INDIAN_RED, CAD_YELLOW, CERULEAN, BURNT_UMBER, ULTRAMARINE, CAD_RED = 1, 2, 4, 5, 10, 6


def line(obj):
    out.append(json.dumps(obj, separators=(",", ":")))


def command(kind, **args):
    global t
    t += 1000
    line({"event": "command", "t": t, "type": kind, "args": args})


def contact(cid, phase, x, y, pressure=1.0):
    line({"event": "contact", "t": t, "id": cid, "phase": phase, "x": round(x, 4), "y": round(y, 4),
          "pressure": pressure, "tool": "mouse", "caps": ["pressure"]})


def stroke(points, pressure=1.0, dt_us=8000):
    """One contact along a polyline, sampled every dt_us."""
    global t, next_id
    cid = next_id
    next_id += 1
    t += 2000
    contact(cid, "down", *points[0], pressure)
    for p in points[1:]:
        t += dt_us
        contact(cid, "move", *p, pressure)
    t += dt_us
    contact(cid, "up", *points[-1], pressure)


def segment(x0, y0, x1, y1, n):
    return [(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n) for i in range(n + 1)]


def tool(name, **settings):
    command("tool.select", tool=name)
    if settings:
        command("tool.settings", tool=name, **settings)


header = {"format": "underglass-session", "version": 1,
          "canvas": {"widthMm": W_MM, "heightMm": H_MM, "widthCells": int(W_MM / CELL), "heightCells": int(H_MM / CELL)},
          "application": "Underglass demo generator", "created": "2026-12-12T00:00:00Z",
          "settings": {"name": "Bird", "fps": 12, "substrate": "glass", "paper_seed": 7, "layers": 2,
                       "pigment_slots": 4, "media": ["watercolour", "impasto"]}}
out.append(json.dumps(header, separators=(",", ":")))

# --- the sky: a loose cerulean and ultramarine wash on layer 1 (watercolour) -------------
command("layer.select", index=0)
command("layer.set", index=0, name="Sky")
tool("brush", size=14.0, load=0.35, water=0.8, hardness=0.2, pigment=CERULEAN)
for i, y in enumerate(range(6, 40, 7)):
    stroke(segment(4, y, W_MM - 4, y + 2, 40), pressure=0.9)
tool("brush", size=10.0, load=0.3, water=0.8, hardness=0.2, pigment=ULTRAMARINE)
for y in (8, 16):
    stroke(segment(10, y, W_MM - 20, y + 3, 36), pressure=0.8)
command("sim.step", dt=0.05, count=10)
command("dry.now", layer=0)

# --- the bird: impasto on layer 2 --------------------------------------------------------
command("layer.select", index=1)
command("layer.set", index=1, name="Bird")
BX, BY = 42.0, 50.0  # body centre, mm
tool("brush", size=4.5, load=0.9, water=0.15, hardness=0.6, pigment=BURNT_UMBER)
# body: an ellipse filled with strokes along its length
# (the tuft trails its handle by a few mm, so each stroke runs on past the outline)
for k in range(-6, 7):
    dy = k * 1.0
    half = 14.0 * math.sqrt(max(0.0, 1.0 - (dy / 6.8) ** 2))
    stroke(segment(BX - half, BY + dy, BX + half + 4.0, BY + dy * 0.9, 18))
    stroke(segment(BX + half + 2.0, BY + dy * 0.9 + 0.5, BX - half - 2.0, BY + dy + 0.5, 18))
# head
for k in range(-3, 4):
    stroke(segment(BX + 8, BY - 4 + k * 1.0, BX + 21, BY - 5 + k * 1.0, 10))
# tail
for k in range(3):
    stroke(segment(BX - 12, BY + k - 1, BX - 22, BY - 3 + k * 3, 10))
# wing: a sweep of indian red above the body
tool("brush", size=4.0, load=0.9, water=0.15, hardness=0.6, pigment=INDIAN_RED)
for k in range(4):
    stroke(segment(BX - 6 + k * 2.5, BY - 2, BX - 14 + k * 3, BY - 16 + k, 12))
# beak
tool("brush", size=2.5, load=1.0, water=0.1, hardness=0.8, pigment=CAD_YELLOW)
stroke(segment(BX + 19, BY - 5, BX + 24, BY - 4, 6))
stroke(segment(BX + 19, BY - 4, BX + 23, BY - 3, 6))
command("sim.step", dt=0.05, count=4)
command("frame.key", label="bird")

# --- animation: every next frame is pushed from the one before ---------------------------
# Like an animator under the camera: a broad, flat push moves the whole bird forward a
# little, a fingertip lifts or lowers the wing, and the next frame starts from that.
for f in range(1, FRAMES):
    command("frame.new")
    phase = math.sin(f * 2 * math.pi / 6.0)   # a wing beat every 6 frames
    prev = math.sin((f - 1) * 2 * math.pi / 6.0)
    lift = (phase - prev) * 3.0              # mm the wing tip moves this frame (up is -y)
    drift = 1.0                              # mm the bird moves forward per frame
    cx = BX + drift * (f - 1)
    tool("finger", size=40.0, strength=1.0, hardness=0.2)
    stroke(segment(cx - 4, BY - 4, cx - 4 + drift, BY - 4, 6), dt_us=16000)
    tool("finger", size=9.0, strength=1.0, hardness=0.4)
    tip = (cx - 9.0, BY - 12.0 - prev * 3.0)
    stroke(segment(tip[0], tip[1], tip[0], tip[1] - lift, 6), dt_us=16000)
    command("sim.step", dt=1.0 / 12.0, count=1)
    if f % 6 == 0:
        command("frame.key", label="beat %d" % (f // 6))

with open(sys.argv[1], "w") as fh:
    fh.write("\n".join(out) + "\n")
print("wrote %s: %d lines" % (sys.argv[1], len(out)), file=sys.stderr)
