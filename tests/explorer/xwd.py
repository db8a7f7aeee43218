"""Reads an XWD screen dump (what Xvfb -fbdir writes) into an (h, w, 3) uint8 array."""
import numpy as np, struct, sys
def read_xwd(path):
    d = open(path, "rb").read()
    h = struct.unpack(">25I", d[:100])
    header_size, version, fmt, depth, w, hgt = h[0], h[1], h[2], h[3], h[4], h[5]
    bpl = h[12]; bpp = h[11]; ncolors = h[19]; byte_order = h[7]
    off = header_size + ncolors * 12
    px = np.frombuffer(d, np.uint8, count=bpl * hgt, offset=off).reshape(hgt, bpl)
    px = px[:, : w * bpp // 8].reshape(hgt, w, bpp // 8)
    if byte_order == 0:  # LSBFirst: B G R X
        return px[:, :, [2, 1, 0]].copy()
    return px[:, :, [1, 2, 3]].copy()
if __name__ == "__main__":  # xwd.py SCREEN OUT.png
    import matplotlib.image as im
    a = read_xwd(sys.argv[1]); print(a.shape); im.imsave(sys.argv[2], a)
