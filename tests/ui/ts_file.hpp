// SPDX-License-Identifier: GPL-3.0-or-later
// Reads a Qt Linguist .ts file (the committed translations) for the
// translation tests: every message with its context, source, translation
// and state, without going through QTranslator.
#pragma once

#include <QFile>
#include <QList>
#include <QMap>
#include <QString>
#include <QXmlStreamReader>

namespace hydrocast::ui::test {

struct TsMessage {
  QString context;
  QString source;
  QString translation;
  QString type;  ///< "", "unfinished", "vanished", "obsolete"
  bool active() const { return type != QLatin1String("vanished") && type != QLatin1String("obsolete"); }
};

struct TsFile {
  QString language;
  QList<TsMessage> messages;
  QString error;
  /// The translation of (context, source), or a null string.
  QString find(const QString& context, const QString& source) const {
    for (const TsMessage& m : messages)
      if (m.context == context && m.source == source && m.active()) return m.translation;
    return QString();
  }
};

inline TsFile read_ts(const QString& path) {
  TsFile f;
  QFile in(path);
  if (!in.open(QIODevice::ReadOnly)) {
    f.error = QStringLiteral("cannot open ") + path;
    return f;
  }
  QXmlStreamReader x(&in);
  QString context;
  TsMessage m;
  while (!x.atEnd()) {
    x.readNext();
    if (!x.isStartElement()) continue;
    const auto n = x.name();
    if (n == QLatin1String("TS")) {
      f.language = x.attributes().value(QLatin1String("language")).toString();
    } else if (n == QLatin1String("context")) {
      context.clear();
    } else if (n == QLatin1String("name")) {
      context = x.readElementText();
    } else if (n == QLatin1String("message")) {
      m = TsMessage{};
      m.context = context;
    } else if (n == QLatin1String("source")) {
      m.source = x.readElementText();
    } else if (n == QLatin1String("translation")) {
      m.type = x.attributes().value(QLatin1String("type")).toString();
      m.translation = x.readElementText(QXmlStreamReader::IncludeChildElements);
      f.messages.append(m);
    }
  }
  if (x.hasError()) f.error = path + QStringLiteral(": ") + x.errorString();
  return f;
}

}  // namespace hydrocast::ui::test
