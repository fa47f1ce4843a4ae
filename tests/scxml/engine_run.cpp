#include "engine_run.hpp"

#include <QBuffer>
#include <QCoreApplication>
#include <QScxmlStateMachine>

#include <map>
#include <pugixml.hpp>

#include "platform.hpp"
#include "scenario/scxml.hpp"

namespace midas::scxml_check {
namespace {

constexpr const char* kPlatformData = "qt_platform";

std::vector<std::string>* g_warnings = nullptr;

void keep_warning(QtMsgType type, const QMessageLogContext&, const QString& message) {
  if (g_warnings && type != QtDebugMsg && type != QtInfoMsg) g_warnings->push_back(message.toStdString());
}

struct Place {
  std::string agent;
  std::string state;
};

std::string attribute(pugi::xml_node n, const char* name) { return n.attribute(name).value(); }

// The chart with the platform bound: a <data> the QObject is given to (Qt's initial values reach
// only declared data) and, per handler, a function calling it. The export itself is unchanged.
// Also the ISEN state of each SCXML state id.
std::string bind_platform(const std::string& chart, const std::vector<std::string>& handlers,
                          std::map<std::string, Place>& places, std::vector<std::string>& problems) {
  pugi::xml_document doc;
  if (!doc.load_string(chart.c_str())) {
    problems.push_back("the chart is not XML");
    return chart;
  }
  pugi::xml_node root = doc.document_element();
  pugi::xml_node dm = root.child("datamodel");
  if (!dm) dm = root.prepend_child("datamodel");
  dm.append_child("data").append_attribute("id").set_value(kPlatformData);
  for (const auto& h : handlers) {
    pugi::xml_node d = dm.append_child("data");
    d.append_attribute("id").set_value(h.c_str());
    std::string fn = "(function (args) { return JSON.parse(" + std::string(kPlatformData) + ".call('" + h +
                     "', JSON.stringify(args === undefined ? {} : args))); })";
    d.append_attribute("expr").set_value(fn.c_str());
  }
  for (pugi::xpath_node agent : doc.select_nodes("//*[@isen:agent]")) {
    std::string name = attribute(agent.node(), "isen:agent");
    for (pugi::xpath_node s : agent.node().select_nodes(".//*[@isen:name]")) {
      if (s.node().attribute("isen:sequence")) continue;  // the agent's run, which holds AllStates
      places[attribute(s.node(), "id")] = {name, attribute(s.node(), "isen:name")};
    }
  }
  struct Out : pugi::xml_writer {
    std::string text;
    void write(const void* data, std::size_t size) override { text.append(static_cast<const char*>(data), size); }
  } out;
  doc.save(out, "  ");
  return out.text;
}

}  // namespace

EngineRun run_in_qt(const std::string& chart, const std::vector<std::string>& handlers, const RecordedRun& recorded) {
  EngineRun run;
  std::map<std::string, Place> places;
  QByteArray bound = QByteArray::fromStdString(bind_platform(chart, handlers, places, run.problems));
  if (!run.problems.empty()) return run;

  g_warnings = &run.problems;
  QtMessageHandler previous = qInstallMessageHandler(keep_warning);
  QBuffer buffer(&bound);
  buffer.open(QIODevice::ReadOnly);
  std::unique_ptr<QScxmlStateMachine> machine(QScxmlStateMachine::fromData(&buffer, QStringLiteral("chart.scxml")));
  for (const QScxmlError& e : machine->parseErrors()) run.problems.push_back(e.toString().toStdString());
  if (run.problems.empty()) {
    Platform platform(recorded.calls);
    std::uint64_t tick = 0;
    QVariantMap initial;
    initial.insert(QString::fromUtf8(kPlatformData), QVariant::fromValue<QObject*>(&platform));
    machine->setInitialValues(initial);
    for (const auto& [id, place] : places)
      machine->connectToState(QString::fromStdString(id), machine.get(), [&run, &tick, place = place](bool active) {
        if (active) run.entries.push_back({tick, place.agent, place.state});
      });
    QObject::connect(machine.get(), &QScxmlStateMachine::finished, [&run] { run.finished = true; });
    machine->start();
    QCoreApplication::processEvents();
    for (tick = 1; tick <= recorded.last_tick && platform.divergence().empty() && !run.finished; ++tick) {
      platform.set_tick(tick);
      auto events = recorded.events.find(tick);
      if (events != recorded.events.end())
        for (const auto& e : events->second) machine->submitEvent(QString::fromStdString(e));
      machine->submitEvent(QString::fromUtf8(scenario::kScxmlTickEvent));
      QCoreApplication::processEvents();
      run.ticks = tick;
    }
    run.calls = platform.calls();
    run.divergence = platform.divergence();
  }
  qInstallMessageHandler(previous);
  g_warnings = nullptr;
  return run;
}

}  // namespace midas::scxml_check
