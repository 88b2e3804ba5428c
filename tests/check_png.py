"""Check PNG files of plyfrac-plot (tests/plot.cmake): each exists, is
WIDTH x HEIGHT pixels, and is not blank: the standard deviation of its
grey levels is above 0.05 (a plain white image has 0; a figure with axes,
labels and a curve has about 0.1-0.3), and a share of its pixels other
than white (the plotted data) is above 0.5 %.
Usage: python3 check_png.py WIDTH HEIGHT FILE..."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as image

width, height = int(sys.argv[1]), int(sys.argv[2])
failed = 0
for path in sys.argv[3:]:
    try:
        pixels = image.imread(path)
    except Exception as e:  # missing or unreadable
        print("%s: cannot read: %s FAIL" % (path, e))
        failed += 1
        continue
    grey = pixels[:, :, :3].mean(axis=2)
    std = float(grey.std())
    coloured = float(((pixels[:, :, :3].max(axis=2) -
                       pixels[:, :, :3].min(axis=2)) > 0.1).mean())
    ok = (pixels.shape[1] == width and pixels.shape[0] == height and
          std > 0.05 and coloured > 0.005)
    print("%s: %d x %d pixels, grey std %.3f, coloured share %.4f %s"
          % (path, pixels.shape[1], pixels.shape[0], std, coloured,
             "ok" if ok else "FAIL"))
    failed += 0 if ok else 1
sys.exit(1 if failed else 0)
