// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/certificate.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QLocale>
#include <QTranslator>
#include <cctype>
#include <cmath>
#include <memory>

namespace hydrocast::report {

namespace {

using accept::StepId;

/// The translation context of the certificate's text.
struct Certificate {
  Q_DECLARE_TR_FUNCTIONS(hydrocast::report::Certificate)
};
QString tr_word(const char* s) { return QCoreApplication::translate("hydrocast::report::Certificate", s); }

/// A number in the installed language's notation (1,25 in German).
QString number(double v, int decimals) {
  if (!std::isfinite(v)) return QStringLiteral("–");
  return QLocale().toString(v, 'f', decimals);
}

int decimals_for(const QString& unit) {
  if (unit == QLatin1String("MPa")) return 3;
  if (unit == QLatin1String("mm")) return 2;
  return 1;
}

Cell text(const QString& t, bool strong = false) {
  Cell c;
  c.text = t;
  c.strong = strong;
  return c;
}

}  // namespace

QString value_text(double v, const std::string& unit) {
  const QString u = to_qstring(unit);
  return std::isfinite(v) ? number(v, decimals_for(u)) + QChar(0x2009) + u : number(v, 0);
}

QString limit_text(const accept::StepResult& s) {
  const QString u = to_qstring(s.unit), n = number(s.limit, decimals_for(u));
  if (s.limit_type == "max") return QStringLiteral("≤ ") + n + QChar(0x2009) + u;
  if (s.limit_type == "min") return QStringLiteral("≥ ") + n + QChar(0x2009) + u;
  return number(s.nominal, decimals_for(u)) + QStringLiteral(" ± ") + n + QChar(0x2009) + u;
}

namespace {

Cell value_cell(double v, const QString& unit, const QString& key) {
  Cell c;
  c.text = value_text(v, unit.toStdString());
  if (std::isfinite(v)) c.value = v;
  c.key = key;
  c.source = QStringLiteral("acceptance");
  return c;
}

QString verdict_word(bool pass) { return pass ? Certificate::tr("pass") : Certificate::tr("FAIL"); }

}  // namespace

QString reason_text(const std::string& r) {
  if (r.empty()) return {};
  if (r == "outside the limit") return Certificate::tr("outside the limit");
  if (r == "no records") return Certificate::tr("not run");
  if (r == "cancelled") return Certificate::tr("cancelled");
  if (r.rfind("crawling", 0) == 0)
    return Certificate::tr("crawling: the speed varies by more than the limit");
  if (r.rfind("not run", 0) == 0) return Certificate::tr("not run: the plan stopped before this step");
  if (r.rfind("pressure alarm", 0) == 0)
    return Certificate::tr("stopped by the pressure alarm") + QStringLiteral(" (") + to_qstring(r) + ')';
  return to_qstring(r);
}

namespace {

/// A figure's key ("extend_2.speed", "decay.coefficient") in words: the record part, then the quantity.
QString figure_label(const std::string& key) {
  static const std::pair<const char*, const char*> words[] = {
      {"speed", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "speed")},
      {"cap_pressure", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "cap-side pressure")},
      {"rod_pressure", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "rod-side pressure")},
      {"first_movement_s", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "time to first movement")},
      {"opposite_pressure",
       QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "pressure in the other chamber")},
      {"net_pressure", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "net starting pressure")},
      {"breakaway_force", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "breakaway force")},
      {"mean_pressure", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "mean pressure during the hold")},
      {"pressure_drop", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "pressure drop during the hold")},
      {"movement", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "movement during the hold")},
      {"proof_pressure", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "proof pressure")},
      {"hold", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "hold time")},
      {"external_leakage", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "external leakage")},
      {"leakage", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "leakage")},
      {"pressure_difference", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "pressure difference")},
      {"coefficient", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "leakage coefficient")},
      {"window", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "evaluated over")},
      {"creep_speed", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "creep speed")},
      {"mean_speed", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "mean speed")},
      {"speed_cv", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "speed variation (CV)")},
      {"extended", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "extended end")},
      {"retracted", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "retracted end")},
      {"decay", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "pressure decay")},
      {"settle", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "settle (creep under load)")},
      {"extend", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "extension")},
      {"retract", QT_TRANSLATE_NOOP("hydrocast::report::Certificate", "retraction")},
  };
  auto word = [&](const std::string& w) -> QString {
    for (const auto& [k, v] : words)
      if (w == k) return tr_word(v);
    // "extend_2": the part and its number; "at_4.0_MPa": the load
    const auto us = w.rfind('_');
    if (w.rfind("at_", 0) == 0)
      return Certificate::tr("at %1 MPa").arg(QString::fromStdString(w.substr(3, w.size() - 7)));
    if (us != std::string::npos && us + 1 < w.size() && std::isdigit(static_cast<unsigned char>(w[us + 1])))
      for (const auto& [k, v] : words)
        if (w.substr(0, us) == k)
          return tr_word(v) + QStringLiteral(" ") + QString::fromStdString(w.substr(us + 1));
    return QString::fromStdString(w);
  };
  const auto dot = key.find('.');
  if (dot == std::string::npos) return word(key);
  return word(key.substr(0, dot)) + QStringLiteral(", ") + word(key.substr(dot + 1));
}

/// What a step's chart shows: channel and scale per record part.
struct Trace {
  Channel channel;
  double scale;
};

Chart step_chart(const accept::Run& run, StepId id) {
  Chart c;
  c.id = QStringLiteral("curve_") + to_qstring(std::string(accept::to_string(id)));
  c.title = step_title(id);
  c.x = {Certificate::tr("time"), QStringLiteral("s"), false, {}, {}};
  Trace tr_ = {Channel::x, 1e3};
  c.y = {Certificate::tr("displacement"), QStringLiteral("mm"), false, {}, {}};
  auto pressure = [&](Channel ch) {
    tr_ = {ch, 1e-6};
    c.y = {ch == Channel::pn ? Certificate::tr("cap-side pressure") : Certificate::tr("rod-side pressure"),
           QStringLiteral("MPa"),
           false,
           {},
           {}};
  };
  switch (id) {
    case StepId::starting_pressure_extend:
    case StepId::proof_pressure:
    case StepId::load_efficiency:
      pressure(Channel::pn);
      break;
    case StepId::starting_pressure_retract:
      pressure(Channel::pr);
      break;
    case StepId::internal_leakage:
      if (run.record(id, "decay")) pressure(Channel::pn);
      break;
    default:
      break;
  }
  const auto recs = run.records_of(id);
  // time from each record's first sample; at most 6 records, each decimated to about 400 points
  int k = 0;
  for (const accept::Record* r : recs) {
    if (r->samples.empty() || k++ >= 6) continue;
    Channel ch = tr_.channel;
    if (id == StepId::proof_pressure && r->part == "retracted") ch = Channel::pr;
    if (id == StepId::internal_leakage && r->part == "settle")
      continue;  // the decay curve stands for the step
    Series s;
    s.name = figure_label(r->part);
    const size_t step = std::max<size_t>(1, r->samples.size() / 400);
    const double t0 = r->samples.front().t;
    for (size_t i = 0; i < r->samples.size(); i += step) {
      const double v = r->samples[i].measured[ch];
      if (std::isfinite(v)) s.points.emplace_back(r->samples[i].t - t0, v * tr_.scale);
    }
    c.series.push_back(std::move(s));
  }
  return c;
}

}  // namespace

QString step_title(StepId id) {
  switch (id) {
    case StepId::trial_run:
      return Certificate::tr("Trial run");
    case StepId::starting_pressure_extend:
      return Certificate::tr("Minimum starting pressure, extending");
    case StepId::starting_pressure_retract:
      return Certificate::tr("Minimum starting pressure, retracting");
    case StepId::proof_pressure:
      return Certificate::tr("Proof pressure");
    case StepId::internal_leakage:
      return Certificate::tr("Internal leakage");
    case StepId::low_pressure_run:
      return Certificate::tr("Low-pressure run (crawling)");
    case StepId::load_efficiency:
      return Certificate::tr("Load efficiency");
    case StepId::stroke:
      return Certificate::tr("Stroke");
  }
  return {};
}

Report build_certificate(const accept::Run& run, const accept::Verdict& v, const rig::RigConfig& rig) {
  Report r;
  r.title = Certificate::tr("Test certificate") + QStringLiteral(" · ") +
            to_qstring(run.info.serial.empty() ? "–" : run.info.serial);
  r.created_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  r.version = QStringLiteral(HC_VERSION);
  r.language = QLocale().bcp47Name();
  auto fact = [&](const QString& k, const std::string& val) {
    r.facts.emplace_back(k, to_qstring(val.empty() ? "–" : val));
  };
  fact(Certificate::tr("Cylinder serial number"), run.info.serial);
  fact(Certificate::tr("Cylinder type"), run.info.cylinder_type.empty() ? QStringLiteral("%1/%2×%3 mm")
                                                                              .arg(rig.cylinder.bore * 1e3)
                                                                              .arg(rig.cylinder.rod * 1e3)
                                                                              .arg(rig.cylinder.stroke * 1e3)
                                                                              .toStdString()
                                                                        : run.info.cylinder_type);
  fact(Certificate::tr("Rated pressure"),
       (number(run.plan.rated_pressure / 1e6, 1) + QStringLiteral(" MPa")).toStdString());
  fact(Certificate::tr("Test rig"), run.info.rig_id.empty() ? rig.id : run.info.rig_id);
  fact(Certificate::tr("Oil"), run.info.oil);
  fact(Certificate::tr("Oil temperature"),
       (number(run.plan.temperature, 1) + QStringLiteral(" °C")).toStdString());
  fact(Certificate::tr("Operator"), run.info.operator_name);
  fact(Certificate::tr("Date of test"), run.info.date);
  fact(Certificate::tr("Test plan"), run.plan.id + (run.plan.name.empty() ? "" : " — " + run.plan.name));
  r.facts.emplace_back(Certificate::tr("Overall verdict"), verdict_word(v.pass));

  Section summary;
  summary.id = QStringLiteral("verdict");
  summary.title = Certificate::tr("Results");
  Table t;
  t.id = QStringLiteral("steps");
  t.caption = Certificate::tr("Each step's measured value against the plan's limit.");
  t.header = {Certificate::tr("Step"), Certificate::tr("Value"), Certificate::tr("Limit"),
              Certificate::tr("Verdict"), Certificate::tr("Note")};
  for (const auto& s : v.steps) {
    const QString key = QStringLiteral("/steps/") + to_qstring(std::string(accept::to_string(s.id)));
    t.rows.push_back({text(step_title(s.id)),
                      value_cell(s.value, to_qstring(s.unit), key + QStringLiteral("/value")),
                      text(limit_text(s)), text(verdict_word(s.pass), true), text(reason_text(s.reason))});
  }
  t.rows.push_back({text(Certificate::tr("Overall verdict"), true), text({}), text({}),
                    text(verdict_word(v.pass), true), text({})});
  Block tb;
  tb.kind = Block::Kind::table;
  tb.table = t;
  summary.blocks.push_back(tb);
  r.sections.push_back(summary);

  for (const auto& s : v.steps) {
    Section sec;
    sec.id = QStringLiteral("step_") + to_qstring(std::string(accept::to_string(s.id)));
    sec.title = step_title(s.id);
    sec.blocks.push_back(Block::paragraph(
        Certificate::tr("Value %1, limit %2: %3.")
            .arg(value_cell(s.value, to_qstring(s.unit), {}).text, limit_text(s), verdict_word(s.pass)) +
        (s.reason.empty() ? QString() : QStringLiteral(" ") + reason_text(s.reason))));
    if (!s.details.empty()) {
      Table d;
      d.id = QStringLiteral("details_") + to_qstring(std::string(accept::to_string(s.id)));
      d.caption = Certificate::tr("Figures of the step.");
      d.header = {Certificate::tr("Figure"), Certificate::tr("Value")};
      const QString base = QStringLiteral("/steps/") + to_qstring(std::string(accept::to_string(s.id))) +
                           QStringLiteral("/details/");
      for (const auto& f : s.details) {
        Cell c = value_cell(f.value, to_qstring(f.unit), base + to_qstring(f.key) + QStringLiteral("/value"));
        if (f.unit.find("m3/(s") != std::string::npos)
          c.text = QLocale().toString(f.value, 'g', 4) + QChar(0x2009) + to_qstring(f.unit);
        d.rows.push_back({text(figure_label(f.key)), c});
      }
      Block db;
      db.kind = Block::Kind::table;
      db.table = d;
      sec.blocks.push_back(db);
    }
    if (!run.records_of(s.id).empty()) sec.blocks.push_back(Block::of_chart(step_chart(run, s.id), 0.32));
    r.sections.push_back(sec);
  }

  if (!run.answers.empty()) {
    Section ops;
    ops.id = QStringLiteral("entries");
    ops.title = Certificate::tr("Operator's entries");
    Table e;
    e.id = QStringLiteral("answers");
    e.header = {Certificate::tr("Step"), Certificate::tr("Question"), Certificate::tr("Answer")};
    for (const auto& [key, answer] : run.answers) {
      const auto dot = key.find('.');
      const std::string step = key.substr(0, dot),
                        prompt = dot == std::string::npos ? "" : key.substr(dot + 1);
      QString question = to_qstring(prompt);
      for (const auto& sp : run.plan.steps)
        if (accept::to_string(sp.id) == step)
          for (const auto& p : sp.prompts)
            if (p.id == prompt)
              question = to_qstring(p.text) +
                         (p.reading ? QStringLiteral(" [") + to_qstring(p.unit) + ']' : QString());
      QString title = to_qstring(step);
      try {
        title = step_title(accept::step_id_from_string(step));
      } catch (const accept::PlanError&) {
      }
      e.rows.push_back({text(title), text(question), text(to_qstring(answer))});
    }
    Block eb;
    eb.kind = Block::Kind::table;
    eb.table = e;
    ops.blocks.push_back(eb);
    r.sections.push_back(ops);
  }
  Section sign;
  sign.id = QStringLiteral("signature");
  sign.title = Certificate::tr("Signature");
  sign.blocks.push_back(Block::paragraph(
      Certificate::tr("Tested by: %1          Signature: ____________________          Date: %2")
          .arg(to_qstring(run.info.operator_name.empty() ? "____________" : run.info.operator_name),
               to_qstring(run.info.date.empty() ? "__________" : run.info.date))));
  r.sections.push_back(sign);
  return r;
}

bool install_language(const QString& code) {
  static std::unique_ptr<QTranslator> installed;
  if (installed) {
    QCoreApplication::removeTranslator(installed.get());
    installed.reset();
  }
  QLocale loc =
      code == QLatin1String("en") ? QLocale(QLocale::English, QLocale::UnitedStates) : QLocale(code);
  loc.setNumberOptions(QLocale::OmitGroupSeparator);
  QLocale::setDefault(loc);
  if (code == QLatin1String("en")) return true;
  auto t = std::make_unique<QTranslator>();
  if (!t->load(QStringLiteral(":/i18n/hydrocast_") + code)) return false;
  QCoreApplication::installTranslator(t.get());
  installed = std::move(t);
  return true;
}

}  // namespace hydrocast::report
