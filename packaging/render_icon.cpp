// SPDX-License-Identifier: GPL-3.0-or-later
// hc-render-icon: renders HydroCast's scalable icon to a square PNG of a
// given size (the hicolor 256x256 icon of the package is made from the SVG
// at build time, so there is one source for the icon).
//   hc-render-icon IN.svg OUT.png SIZE
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: hc-render-icon IN.svg OUT.png SIZE_PX\n");
    return 2;
  }
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  const int size = std::atoi(argv[3]);
  if (size < 16 || size > 4096) {
    std::fprintf(stderr, "hc-render-icon: size %s px out of range (16 to 4096 px)\n", argv[3]);
    return 2;
  }
  QSvgRenderer svg(QString::fromLocal8Bit(argv[1]));
  if (!svg.isValid()) {
    std::fprintf(stderr, "hc-render-icon: %s: not a readable SVG file\n", argv[1]);
    return 1;
  }
  QImage img(size, size, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::transparent);
  {
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    svg.render(&p, QRectF(0, 0, size, size));
  }
  if (!img.save(QString::fromLocal8Bit(argv[2]), "PNG")) {
    std::fprintf(stderr, "hc-render-icon: cannot write %s\n", argv[2]);
    return 1;
  }
  return 0;
}
