#!/usr/bin/python3
# X11 helpers for the editor's real-input tests (tests/gui/*.sh), on the Debian python with
# python3-xlib (/usr/bin/python3; the pyenv python on PATH has no Xlib):
#   xhelper.py shot OUT.png [X Y W H]  the screen (or a rectangle of it) as PNG, to look at
#   xhelper.py pixel X Y               prints the screen pixel's "R G B"
#   xhelper.py wait-change X Y W H S   waits up to S seconds until some pixel of the
#                                      rectangle differs from its first colour; exit 1 if not
#   xhelper.py frames WINDOW N [S]     waits (up to S seconds, default 30) until WINDOW has
#                                      been redrawn N times (the editor redraws every
#                                      frame), so input sent before has been handled; exit
#                                      1 on time-out
#   xhelper.py no-repeat               turns key auto-repeat off (a key held over a few
#                                      slow frames must not type twice)
#   xhelper.py settle X Y W H S        waits (up to S seconds) until the rectangle has not
#                                      changed for 1.5 s and prints a hash of it
#   xhelper.py red PNG [X Y W H]       prints how many pixels of the PNG (or of a rectangle
#                                      of it) are red: the viewer's colour for faces where
#                                      the solid intersects (not the orange text, not grey)
#   xhelper.py drop WINDOW X Y FILE    drags FILE (as a file:// text/uri-list) onto the X
#                                      window WINDOW at root position X,Y through the XDND
#                                      protocol, as a file manager does; exit 1 when the
#                                      target refuses or never finishes
import os
import select
import struct
import sys
import time
import urllib.parse
import zlib

from Xlib import X, Xatom, display
from Xlib.ext import damage
from Xlib.protocol import event


def grab(d, x, y, w, h):
    """Screen pixels as rows of (r, g, b) bytes; Xvfb's 24-bit visual is BGRX."""
    raw = d.screen().root.get_image(x, y, w, h, X.ZPixmap, 0xFFFFFFFF).data
    rows = []
    for j in range(h):
        line = raw[j * w * 4:(j + 1) * w * 4]
        rgb = bytearray(w * 3)
        rgb[0::3], rgb[1::3], rgb[2::3] = line[2::4], line[1::4], line[0::4]
        rows.append(bytes(rgb))
    return rows


def write_png(path, w, h, rows):
    def chunk(tag, data):
        c = tag + data
        return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)
    body = zlib.compress(b"".join(b"\0" + r for r in rows), 6)
    with open(path + ".tmp", "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", body) + chunk(b"IEND", b""))
    os.replace(path + ".tmp", path)


def shot(d, out, rect=None):
    g = d.screen().root.get_geometry()
    x, y, w, h = rect or (0, 0, g.width, g.height)
    write_png(out, w, h, grab(d, x, y, w, h))


def read_png(path):
    """(width, height, rows of RGB bytes) of an 8-bit, non-interlaced RGB or RGBA PNG, as
    the editor's F12 screenshots (stb_image_write) and write_png above make them."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit("%s is not a PNG" % path)
    pos, idat = 8, b""
    while pos < len(data):
        n, tag = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if tag == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                sys.exit("%s: only 8-bit RGB/RGBA non-interlaced PNGs are read" % path)
        elif tag == b"IDAT":
            idat += body
        pos += 12 + n
    bpp = 3 if ctype == 2 else 4
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for j in range(h):
        ftype, line = raw[j * (stride + 1)], bytearray(raw[j * (stride + 1) + 1:(j + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        rgb = bytearray(w * 3)
        for k in range(3):
            rgb[k::3] = line[k::bpp]
        rows.append(bytes(rgb))
    return w, h, rows


def count_red(rows, x, y, w, h):
    """Pixels that are clearly red: the intersection colour (0.9, 0.06, 0.06) shaded, with
    its highlight; the text's orange keeps g / r above 0.5 and grey has r close to g."""
    n = 0
    for row in rows[y:y + h]:
        px = row[3 * x:3 * (x + w)]
        for r, g, b in zip(px[0::3], px[1::3], px[2::3]):
            if r >= 90 and g * 100 < 42 * r and b * 100 < 42 * r:
                n += 1
    return n


def wait_change(d, x, y, w, h, seconds):
    first = grab(d, x, y, w, h)
    end = time.time() + seconds
    while time.time() < end:
        time.sleep(0.2)
        if grab(d, x, y, w, h) != first:
            return 0
    return 1


def frames(d, window_id, n, seconds):
    """Counts redraws of the window through the DAMAGE extension. A software GL driver may
    put one frame up in several pieces, so damage closer than 5 ms together is one frame."""
    window = d.create_resource_object("window", window_id)
    d.damage_query_version()  # the protocol wants this before any other request
    dmg = window.damage_create(damage.DamageReportNonEmpty)
    deadline, count, last = time.time() + seconds, 0, 0.0
    try:
        while count < n:
            ev = next_event(d, deadline)
            if ev is None:
                return 1
            if ev.type == d.extension_event.DamageNotify:
                d.damage_subtract(dmg, X.NONE, X.NONE)
                now = time.time()
                if now - last > 0.005:
                    count += 1
                last = now
        return 0
    finally:
        d.damage_destroy(dmg)
        d.flush()


def settle(d, x, y, w, h, seconds):
    end, last, same_since = time.time() + seconds, None, time.time()
    while time.time() < end:
        now = grab(d, x, y, w, h)
        if now != last:
            last, same_since = now, time.time()
        elif time.time() - same_since >= 1.5:
            print(zlib.crc32(b"".join(now)))
            return 0
        time.sleep(0.25)
    return 1


def next_event(d, deadline):
    while True:
        if d.pending_events():
            return d.next_event()
        left = deadline - time.time()
        if left <= 0:
            return None
        select.select([d.fileno()], [], [], left)


def drop(d, target_id, x, y, path):
    atom = d.intern_atom
    uri = "file://" + urllib.parse.quote(os.path.abspath(path)) + "\r\n"
    uri_list, selection = atom("text/uri-list"), atom("XdndSelection")
    target = d.create_resource_object("window", target_id)
    aware = target.get_full_property(atom("XdndAware"), Xatom.ATOM)
    if not aware:
        sys.exit("window 0x%x is not XdndAware" % target_id)
    version = min(5, aware.value[0])
    root = d.screen().root
    source = root.create_window(0, 0, 1, 1, 0, X.CopyFromParent)
    source.set_selection_owner(selection, X.CurrentTime)

    def send(name, data):
        ev = event.ClientMessage(window=target, client_type=atom(name), data=(32, data))
        target.send_event(ev, event_mask=X.NoEventMask)
        d.flush()

    send("XdndEnter", [source.id, version << 24, uri_list, 0, 0])
    send("XdndPosition", [source.id, 0, (x << 16) | y, X.CurrentTime, atom("XdndActionCopy")])
    deadline, accepted, dropped = time.time() + 10, False, False
    while True:
        ev = next_event(d, deadline)
        if ev is None:
            sys.exit("drop: no %s from the editor" % ("XdndFinished" if dropped else "XdndStatus"))
        if ev.type == X.ClientMessage and ev.client_type == atom("XdndStatus"):
            accepted = bool(ev.data[1][1] & 1)
            if not accepted:
                send("XdndLeave", [source.id, 0, 0, 0, 0])
                sys.exit("drop: the editor refused text/uri-list")
            if not dropped:
                send("XdndDrop", [source.id, 0, X.CurrentTime, 0, 0])
                dropped = True
        elif ev.type == X.SelectionRequest:
            # The target asks for the dragged data: put it on its property and say so.
            ok = ev.target == uri_list and ev.selection == selection
            if ok:
                ev.requestor.change_property(ev.property, uri_list, 8, uri.encode())
            reply = event.SelectionNotify(time=ev.time, requestor=ev.requestor,
                                          selection=ev.selection, target=ev.target,
                                          property=ev.property if ok else X.NONE)
            ev.requestor.send_event(reply, event_mask=X.NoEventMask)
            d.flush()
        elif ev.type == X.ClientMessage and ev.client_type == atom("XdndFinished"):
            # The spec's "accepted" is bit 0; GLFW sends the byte count it read there.
            if version >= 5 and ev.data[1][1] == 0:
                sys.exit("drop: the editor finished without accepting the drop")
            return 0


def main(argv):
    cmd = argv[1] if len(argv) > 1 else ""
    if cmd == "red" and len(argv) in (3, 7):  # a file: no display needed
        w, h, rows = read_png(argv[2])
        rect = tuple(map(int, argv[3:7])) if len(argv) == 7 else (0, 0, w, h)
        print(count_red(rows, *rect))
        return 0
    d = display.Display()
    if cmd == "shot" and len(argv) in (3, 7):
        shot(d, argv[2], tuple(map(int, argv[3:7])) if len(argv) == 7 else None)
        return 0
    if cmd == "pixel" and len(argv) == 4:
        row = grab(d, int(argv[2]), int(argv[3]), 1, 1)[0]
        print(row[0], row[1], row[2])
        return 0
    if cmd == "wait-change" and len(argv) == 7:
        return wait_change(d, *map(int, argv[2:6]), float(argv[6]))
    if cmd == "frames" and len(argv) in (4, 5):
        return frames(d, int(argv[2], 0), int(argv[3]), float(argv[4]) if len(argv) == 5 else 30)
    if cmd == "no-repeat" and len(argv) == 2:
        d.change_keyboard_control(auto_repeat_mode=X.AutoRepeatModeOff)
        d.sync()
        return 0
    if cmd == "settle" and len(argv) == 7:
        return settle(d, *map(int, argv[2:6]), float(argv[6]))
    if cmd == "drop" and len(argv) == 6:
        return drop(d, int(argv[2], 0), int(argv[3]), int(argv[4]), argv[5])
    sys.exit("usage: see the header of " + argv[0])


if __name__ == "__main__":
    sys.exit(main(sys.argv))
