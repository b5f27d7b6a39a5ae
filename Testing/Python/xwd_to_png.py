"""Convert an xwd screen dump (ZPixmap, 24/32-bit TrueColor, as Xvfb writes it) to PNG, and a crop
of it (x0 y0 x1 y1) to a second PNG; fail if the crop is blank (a uniform image).

    xwd_to_png.py SCREEN.xwd SCREEN.png CROP.png X0 Y0 X1 Y1
"""
import struct
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

data = open(sys.argv[1], "rb").read()
h = struct.unpack(">25I", data[:100])  # the XWDFileHeader, 25 big-endian CARD32
header_size, byte_order, width, height = h[0], h[7], h[4], h[5]
bytes_per_line, ncolors = h[12], h[19]
offset = header_size + 12 * ncolors  # the window name follows the header, then the colormap
step = bytes_per_line // width
px = np.frombuffer(data[offset:offset + bytes_per_line * height], dtype=np.uint8)
px = px.reshape(height, bytes_per_line)[:, :step * width].reshape(height, width, step)
rgb = np.ascontiguousarray(px[:, :, [2, 1, 0]] if byte_order == 0 else px[:, :, [1, 2, 3]])
plt.imsave(sys.argv[2], rgb)
x0, y0, x1, y1 = (int(v) for v in sys.argv[4:8])
crop = np.ascontiguousarray(rgb[y0:y1, x0:x1])
plt.imsave(sys.argv[3], crop)
std = float(crop.astype(float).std())
print("screenshot %dx%d, panel crop %dx%d, grey-level std %.1f" % (width, height, x1 - x0,
                                                                 y1 - y0, std))
sys.exit(0 if std > 10 else 1)
