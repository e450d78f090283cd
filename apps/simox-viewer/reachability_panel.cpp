#include "reachability_panel.hpp"

#include "loaded_model.hpp"

#include <VirtualRobot/Robot.h>

#include <simox/core/exception.hpp>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QMetaObject>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <exception>

namespace simox::viewer
{

ReachabilityPanel::ReachabilityPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    layout->addLayout(form);
    robots_ = new QComboBox(this);
    robots_->setObjectName("reach-robot");
    form->addRow("Robot", robots_);
    sets_ = new QComboBox(this);
    sets_->setObjectName("reach-set");
    sets_->setToolTip("The robot's node sets that are kinematic chains");
    form->addRow("Node set", sets_);
    auto number = [this](const char* name, double lo, double hi, double value, const char* suffix, int decimals)
    {
        auto* box = new QDoubleSpinBox(this);
        box->setObjectName(name);
        box->setDecimals(decimals);
        box->setRange(lo, hi);
        box->setValue(value);
        box->setSuffix(suffix);
        return box;
    };
    stepMm_ = number("reach-step-mm", 1.0, 1000.0, 20.0, " mm", 1);
    form->addRow("Step", stepMm_);
    stepRad_ = number("reach-step-rad", 0.01, 3.2, 0.4, " rad", 2);
    form->addRow("Rotation step", stepRad_);
    samples_ = new QSpinBox(this);
    samples_->setObjectName("reach-samples");
    samples_->setRange(1, 2000000000);
    samples_->setValue(200000);
    form->addRow("Samples", samples_);
    seed_ = new QSpinBox(this);
    seed_->setObjectName("reach-seed");
    seed_->setRange(0, 1000000000);
    form->addRow("Seed", seed_);

    auto* buttons = new QHBoxLayout;
    build_ = new QPushButton("Build", this);
    build_->setObjectName("reach-build");
    load_ = new QPushButton("Load...", this);
    load_->setObjectName("reach-load");
    save_ = new QPushButton("Save...", this);
    save_->setObjectName("reach-save");
    buttons->addWidget(build_);
    buttons->addWidget(load_);
    buttons->addWidget(save_);
    layout->addLayout(buttons);
    progress_ = new QProgressBar(this);
    progress_->setObjectName("reach-progress");
    progress_->setRange(0, 100);
    progress_->setValue(0);
    layout->addWidget(progress_);
    statusLabel_ = new QLabel(this);
    statusLabel_->setObjectName("reach-status");
    statusLabel_->setWordWrap(true);
    layout->addWidget(statusLabel_);

    auto* show = new QFormLayout;
    layout->addLayout(show);
    display_ = new QComboBox(this);
    display_->setObjectName("reach-display");
    display_->addItem("Hidden", static_cast<int>(Display::Hidden));
    display_->addItem("Voxels", static_cast<int>(Display::Voxels));
    display_->addItem("Cut through x", static_cast<int>(Display::CutX));
    display_->addItem("Cut through y", static_cast<int>(Display::CutY));
    display_->addItem("Cut through z", static_cast<int>(Display::CutZ));
    display_->setCurrentIndex(1);
    show->addRow("Show", display_);
    cutAt_ = number("reach-cut-at", -100000.0, 100000.0, 0.0, " mm", 1);
    cutAt_->setToolTip("Where the cut goes, in the map's base frame");
    show->addRow("Cut at", cutAt_);
    minEntry_ = new QSpinBox(this);
    minEntry_->setObjectName("reach-min-entry");
    minEntry_->setRange(1, 255);
    show->addRow("Minimum entry", minEntry_);
    queryLabel_ = new QLabel(this);
    queryLabel_->setObjectName("reach-query");
    queryLabel_->setWordWrap(true);
    layout->addWidget(queryLabel_);
    layout->addStretch(1);

    connect(robots_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { makeSession(); });
    connect(build_, &QPushButton::clicked, this,
            [this]
            {
                if (isBuilding())
                    task_.requestCancel(); // the button says Stop while building
                else
                    startBuild();
            });
    connect(load_, &QPushButton::clicked, this,
            [this]
            {
                const QString file = QFileDialog::getOpenFileName(this, "Load a reachability map", QString(),
                                                                  "Workspace maps (*.bin);;All files (*)");
                if (file.isEmpty())
                    return;
                try
                {
                    loadMap(file.toStdString());
                }
                catch (const std::exception& e)
                {
                    QMessageBox::warning(this, "Cannot load the map", QString::fromStdString(e.what()));
                }
            });
    connect(save_, &QPushButton::clicked, this,
            [this]
            {
                const QString file = QFileDialog::getSaveFileName(this, "Save the reachability map", QString(),
                                                                  "Workspace maps (*.bin)");
                if (file.isEmpty() || !session_)
                    return;
                try
                {
                    session_->save(file.toStdString());
                    showStatus("Saved " + file);
                }
                catch (const std::exception& e)
                {
                    QMessageBox::warning(this, "Cannot save the map", QString::fromStdString(e.what()));
                }
            });
    auto redraw = [this]
    {
        syncEnabled();
        changed();
    };
    connect(display_, qOverload<int>(&QComboBox::currentIndexChanged), this, redraw);
    connect(cutAt_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, redraw);
    connect(minEntry_, qOverload<int>(&QSpinBox::valueChanged), this, redraw);
    setModel(nullptr);
}

ReachabilityPanel::~ReachabilityPanel()
{
    task_.stop();
}

void ReachabilityPanel::setModel(const LoadedModel* model)
{
    task_.stop();
    model_ = model;
    fillRobots();
}

void ReachabilityPanel::fillRobots()
{
    {
        const QSignalBlocker blocker(robots_);
        robots_->clear();
        if (model_)
            for (const VirtualRobot::RobotPtr& r : model_->robots())
                robots_->addItem(QString::fromStdString(r->getName()));
    }
    makeSession();
}

void ReachabilityPanel::makeSession()
{
    task_.stop();
    const bool hadMap = session_ && session_->hasMap();
    session_.reset();
    const int robot = robots_->currentIndex();
    if (model_ && robot >= 0)
    {
        session_ = std::make_unique<ReachabilitySession>(model_->robots().at(static_cast<std::size_t>(robot)));
        showStatus("No map: load one or build one");
    }
    else
        showStatus("Open a robot or scene to build reachability maps");
    fillSets();
    progress_->setValue(0);
    updateQuery();
    if (hadMap)
        changed();
}

void ReachabilityPanel::fillSets()
{
    const QSignalBlocker blocker(sets_);
    const QString previous = sets_->currentText();
    sets_->clear();
    if (session_)
        for (const std::string& s : session_->chainSets())
            sets_->addItem(QString::fromStdString(s));
    sets_->setCurrentIndex(std::max(0, sets_->findText(previous)));
    syncEnabled();
}

void ReachabilityPanel::loadMap(const std::string& file)
{
    if (!session_)
        throw Exception(file + ": open a robot first");
    task_.stop();
    session_->load(file);
    const int set = sets_->findText(QString::fromStdString(session_->map().info().nodeSet));
    if (set >= 0)
        sets_->setCurrentIndex(set);
    progress_->setValue(100);
    showStatus(QString::fromStdString("Loaded " + file + ": " + session_->describeMap()));
    updateQuery();
    syncEnabled();
    changed();
}

void ReachabilityPanel::setBuildSettings(int samples, int seed, double stepMm, double stepRad)
{
    samples_->setValue(samples);
    seed_->setValue(seed);
    stepMm_->setValue(stepMm);
    stepRad_->setValue(stepRad);
}

bool ReachabilityPanel::startBuild()
{
    if (!session_ || isBuilding())
        return false;
    if (sets_->currentIndex() < 0)
    {
        showStatus("The robot has no node set that is a kinematic chain");
        return false;
    }
    ReachBuildSettings settings;
    settings.nodeSet = sets_->currentText().toStdString();
    settings.stepMm = stepMm_->value();
    settings.stepRad = stepRad_->value();
    settings.samples = static_cast<std::uint64_t>(samples_->value());
    settings.seed = static_cast<std::uint64_t>(seed_->value());
    progress_->setValue(0);
    showStatus(QString("Building a map of %1 with %2 samples...").arg(sets_->currentText()).arg(samples_->value()));
    ReachabilitySession* session = session_.get();
    task_.start(
        this,
        [this, session, settings]
        {
            outcome_ = session->build(settings, task_.cancelFlag(),
                                      [this](const workspace::FillProgress& p)
                                      {
                                          const std::uint64_t done = p.samplesDone, total = p.samplesTotal;
                                          QMetaObject::invokeMethod(
                                              this, [this, done, total] { showProgress(done, total); },
                                              Qt::QueuedConnection);
                                      });
        },
        [this] { buildFinished(); });
    syncEnabled();
    return true;
}

void ReachabilityPanel::waitForBuild()
{
    buildFinished();
}

void ReachabilityPanel::buildFinished()
{
    if (!task_.join())
        return;
    showStatus(QString::fromStdString(outcome_.summary()));
    if (outcome_.ran)
        progress_->setValue(outcome_.cancelled ? progress_->value() : 100);
    updateQuery();
    syncEnabled();
    if (outcome_.ran)
        changed();
}

void ReachabilityPanel::showProgress(std::uint64_t done, std::uint64_t total)
{
    if (isBuilding() && total > 0)
        progress_->setValue(static_cast<int>(100 * done / total));
}

int ReachabilityPanel::progressPercent() const
{
    return progress_->value();
}

void ReachabilityPanel::setDisplay(Display display, double cutAtMm, int minEntry)
{
    const QSignalBlocker a(display_), b(cutAt_), c(minEntry_);
    display_->setCurrentIndex(std::max(0, display_->findData(static_cast<int>(display))));
    cutAt_->setValue(cutAtMm);
    minEntry_->setValue(minEntry);
    syncEnabled();
    changed();
}

void ReachabilityPanel::updateQuery()
{
    if (!session_ || !session_->hasMap() || isBuilding())
        queryLabel_->setText(QString());
    else
        queryLabel_->setText(QString::fromStdString(session_->queryTcp().summary()));
}

QString ReachabilityPanel::queryText() const
{
    return queryLabel_->text();
}

void ReachabilityPanel::drawReach(simox::visualization::DrawList& list) const
{
    if (!session_ || !session_->hasMap() || isBuilding())
        return;
    const auto display = static_cast<Display>(display_->currentData().toInt());
    if (display == Display::Hidden)
        return;
    if (!drawn_)
    {
        ReachDrawSettings settings;
        settings.minEntry = minEntry_->value();
        settings.cutAt = cutAt_->value();
        settings.cutAxis =
            display == Display::CutX ? 'x' : display == Display::CutY ? 'y' : display == Display::CutZ ? 'z' : 0;
        drawn_.emplace();
        try
        {
            session_->draw(*drawn_, settings);
        }
        catch (const std::exception& e)
        {
            // A cut outside the map: the view shows nothing of it, the status says why.
            statusLabel_->setText(QString::fromStdString(e.what()));
        }
    }
    // The mesh is made once per map and display; joint moves only move it with the base.
    const Pose base = session_->basePose();
    for (simox::visualization::MeshItem& item : drawn_->meshes)
        item.pose = base;
    list.append(*drawn_);
}

void ReachabilityPanel::changed()
{
    drawn_.reset();
    emit reachChanged();
}

void ReachabilityPanel::showStatus(const QString& text)
{
    status_ = text;
    statusLabel_->setText(text);
    emit statusMessage(text);
}

void ReachabilityPanel::syncEnabled()
{
    const bool idle = !isBuilding();
    for (QWidget* widget : std::initializer_list<QWidget*>{robots_, sets_, stepMm_, stepRad_, samples_, seed_, load_})
        widget->setEnabled(idle);
    build_->setEnabled(session_ != nullptr && sets_->count() > 0);
    build_->setText(idle ? "Build" : "Stop");
    save_->setEnabled(idle && session_ && session_->hasMap());
    const auto display = static_cast<Display>(display_->currentData().toInt());
    cutAt_->setEnabled(display == Display::CutX || display == Display::CutY || display == Display::CutZ);
}

} // namespace simox::viewer
