#include "planning_panel.hpp"

#include "loaded_model.hpp"

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <exception>

namespace simox::viewer
{

namespace
{

/// The start and goal combo boxes' entry for the captured slider values (data -1); the scene's
/// configurations have their index as data.
constexpr int kCaptured = -1;
/// Playback: the whole path in about 3 s.
constexpr int kTickMs = 30;
constexpr int kStepsPerTick = PlanningPanel::kPlaybackSteps * kTickMs / 3000;

} // namespace

PlanningPanel::PlanningPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    layout->addLayout(form);
    auto combo = [this](const char* name)
    {
        auto* box = new QComboBox(this);
        box->setObjectName(name);
        return box;
    };
    robots_ = combo("planning-robot");
    form->addRow("Robot", robots_);
    sets_ = combo("planning-set");
    form->addRow("Node set", sets_);

    auto stateRow = [&](const char* label, QComboBox*& box, const char* name, QPushButton*& button,
                        const char* buttonName)
    {
        auto* row = new QHBoxLayout;
        box = combo(name);
        row->addWidget(box, 1);
        button = new QPushButton("Capture", this);
        button->setObjectName(buttonName);
        button->setToolTip("Use the joint sliders' current values");
        row->addWidget(button);
        form->addRow(label, row);
    };
    stateRow("Start", start_, "planning-start", captureStart_, "planning-capture-start");
    stateRow("Goal", goal_, "planning-goal", captureGoal_, "planning-capture-goal");

    planners_ = combo("planning-planner");
    planners_->setToolTip("Every planner the plugin registry found");
    form->addRow("Planner", planners_);
    timeLimit_ = new QDoubleSpinBox(this);
    timeLimit_->setObjectName("planning-time-limit");
    timeLimit_->setRange(0.1, 600.0);
    timeLimit_->setValue(5.0);
    timeLimit_->setSuffix(" s");
    form->addRow("Time limit", timeLimit_);
    seed_ = new QSpinBox(this);
    seed_->setObjectName("planning-seed");
    seed_->setRange(0, 1000000000);
    form->addRow("Seed", seed_);

    plan_ = new QPushButton("Plan", this);
    plan_->setObjectName("planning-plan");
    layout->addWidget(plan_);
    statusLabel_ = new QLabel(this);
    statusLabel_->setObjectName("planning-status");
    statusLabel_->setWordWrap(true);
    layout->addWidget(statusLabel_);

    auto* playRow = new QHBoxLayout;
    play_ = new QPushButton("Play", this);
    play_->setObjectName("planning-play");
    play_->setCheckable(true);
    playRow->addWidget(play_);
    playback_ = new QSlider(Qt::Horizontal, this);
    playback_->setObjectName("planning-playback");
    playback_->setRange(0, kPlaybackSteps);
    playRow->addWidget(playback_, 1);
    layout->addLayout(playRow);
    layout->addStretch(1);
    timer_ = new QTimer(this);
    timer_->setInterval(kTickMs);

    connect(robots_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { fillSets(); });
    connect(sets_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { makeSession(); });
    connect(captureStart_, &QPushButton::clicked, this,
            [this] { capture(start_, capturedStart_); });
    connect(captureGoal_, &QPushButton::clicked, this, [this] { capture(goal_, capturedGoal_); });
    connect(plan_, &QPushButton::clicked, this, [this] { startPlan(); });
    connect(play_, &QPushButton::toggled, this, &PlanningPanel::setPlaying);
    connect(playback_, &QSlider::valueChanged, this,
            [this](int value) { showPathAt(static_cast<double>(value) / kPlaybackSteps); });
    connect(timer_, &QTimer::timeout, this, &PlanningPanel::playTick);
    setModel(nullptr);
}

PlanningPanel::~PlanningPanel()
{
    stopWorker();
}

void PlanningPanel::stopWorker()
{
    task_.stop();
}

void PlanningPanel::setConfig(const plugin::Config& config)
{
    config_ = config;
    makeSession();
}

void PlanningPanel::setModel(const LoadedModel* model)
{
    stopWorker();
    model_ = model;
    const QSignalBlocker blocker(robots_);
    robots_->clear();
    if (model_)
        for (const auto& robot : model_->robots())
            robots_->addItem(QString::fromStdString(robot->getName()));
    fillSets();
}

void PlanningPanel::fillSets()
{
    {
        const QSignalBlocker blocker(sets_);
        sets_->clear();
        const int robot = robots_->currentIndex();
        if (model_ && robot >= 0)
            for (const auto& set :
                 model_->robots().at(static_cast<std::size_t>(robot))->getRobotNodeSets())
                sets_->addItem(QString::fromStdString(set->getName()));
    }
    makeSession();
}

void PlanningPanel::makeSession()
{
    stopWorker();
    setPlaying(false);
    const bool hadPath = session_ && !session_->path().empty();
    session_.reset();
    capturedStart_.reset();
    capturedGoal_.reset();
    const int robot = robots_->currentIndex();
    if (!model_ || robot < 0)
        showStatus(model_ ? "No robot to plan for" : "Open a robot or scene to plan");
    else if (sets_->currentIndex() < 0)
        showStatus("The robot has no node set");
    else
    {
        try
        {
            if (!config_)
                config_ = plugin::loadConfig(plugin::ConfigSearch::fromEnvironment());
            session_ = std::make_unique<PlanningSession>(
                model_->scene(), model_->robots().at(static_cast<std::size_t>(robot)),
                sets_->currentText().toStdString(), *config_);
            showStatus("Ready");
        }
        catch (const std::exception& e)
        {
            showStatus(QString("Cannot plan: ") + e.what());
        }
    }
    {
        const QSignalBlocker blocker(planners_);
        const QString previous = planners_->currentText();
        planners_->clear();
        if (session_)
            for (const std::string& name : session_->planners())
                planners_->addItem(QString::fromStdString(name));
        int index = planners_->findText(previous.isEmpty() ? "birrt" : previous);
        if (index < 0)
            index = planners_->findText("birrt");
        planners_->setCurrentIndex(index < 0 ? 0 : index);
    }
    fillConfigurations();
    syncEnabled();
    if (hadPath)
        emit pathChanged();
}

void PlanningPanel::fillConfigurations()
{
    for (QComboBox* box : {start_, goal_})
    {
        const QSignalBlocker blocker(box);
        box->clear();
        if (!session_)
            continue;
        int index = 0;
        for (const std::string& name : session_->configurationNames())
            box->addItem(QString::fromStdString(name), index++);
        box->addItem("captured slider values", kCaptured);
    }
    if (!session_)
        return;
    // The current values until captured again.
    capturedStart_ = capturedGoal_ = session_->currentState();
    // Start at the first configuration, the goal at the second (or the captured values).
    start_->setCurrentIndex(0);
    goal_->setCurrentIndex(goal_->count() > 2 ? 1 : goal_->count() - 1);
}

void PlanningPanel::capture(QComboBox* which, std::optional<planning::State>& captured)
{
    if (!session_)
        return;
    captured = session_->currentState();
    which->setCurrentIndex(which->findData(kCaptured));
    showStatus("Captured the slider values as the " +
               QString(which == start_ ? "start" : "goal"));
}

std::optional<planning::State>
PlanningPanel::chosenState(QComboBox* which, const std::optional<planning::State>& captured)
{
    if (which->currentIndex() < 0)
        return std::nullopt;
    if (which->currentData().toInt() == kCaptured)
        return captured;
    return session_->configuration(which->currentText().toStdString());
}

bool PlanningPanel::startPlan()
{
    if (!session_ || isPlanning())
        return false;
    setPlaying(false);
    PlanRequest request;
    request.planner = planners_->currentText().toStdString();
    request.timeLimitSeconds = timeLimit_->value();
    request.seed = static_cast<std::uint64_t>(seed_->value());
    try
    {
        const std::optional<planning::State> start = chosenState(start_, capturedStart_);
        const std::optional<planning::State> goal = chosenState(goal_, capturedGoal_);
        if (!start || !goal)
        {
            showStatus("Choose a start and a goal");
            return false;
        }
        request.start = *start;
        request.goal = *goal;
    }
    catch (const std::exception& e)
    {
        showStatus(e.what());
        return false;
    }
    if (!session_->path().empty())
    {
        session_->clearPath();
        emit pathChanged();
    }
    runningPlanner_ = request.planner;
    showStatus(QString::fromStdString("Planning with " + request.planner + " (at most " +
                                      QString::number(request.timeLimitSeconds).toStdString() +
                                      " s)..."));
    PlanningSession* session = session_.get();
    task_.start(
        this, [this, session, request] { outcome_ = session->plan(request, task_.cancelFlag()); },
        [this] { planFinished(); });
    syncEnabled();
    return true;
}

void PlanningPanel::waitForPlan()
{
    planFinished();
}

void PlanningPanel::planFinished()
{
    // A queued call after waitForPlan() or stopWorker() already joined: nothing left to do.
    if (!task_.join())
        return;
    showStatus(QString::fromStdString(outcome_.summary(runningPlanner_)));
    syncEnabled();
    if (outcome_.solved())
    {
        const QSignalBlocker blocker(playback_);
        playback_->setValue(0);
        showPathAt(0.0);
        emit pathChanged();
    }
}

void PlanningPanel::showPathAt(double t)
{
    if (!session_ || session_->path().empty() || isPlanning())
        return;
    session_->apply(session_->stateAt(t));
    emit jointValuesChanged();
}

void PlanningPanel::setPlaying(bool playing)
{
    if (playing && (isPlanning() || !session_ || session_->path().empty()))
        playing = false;
    {
        const QSignalBlocker blocker(play_);
        play_->setChecked(playing);
        play_->setText(playing ? "Pause" : "Play");
    }
    if (!playing)
    {
        timer_->stop();
        return;
    }
    if (playback_->value() >= kPlaybackSteps)
        playback_->setValue(0);
    timer_->start();
}

void PlanningPanel::playTick()
{
    const int next = std::min(playback_->value() + kStepsPerTick, kPlaybackSteps);
    playback_->setValue(next);
    if (next >= kPlaybackSteps)
        setPlaying(false);
}

void PlanningPanel::drawPath(simox::visualization::DrawList& list) const
{
    if (session_ && !task_.running())
        session_->drawPath(list);
}

void PlanningPanel::showStatus(const QString& text)
{
    status_ = text;
    statusLabel_->setText(text);
    emit statusMessage(text);
}

void PlanningPanel::syncEnabled()
{
    const bool idle = !isPlanning();
    for (QWidget* widget : std::initializer_list<QWidget*>{robots_, sets_, start_, goal_,
                                                           captureStart_, captureGoal_, planners_,
                                                           timeLimit_, seed_})
        widget->setEnabled(idle);
    plan_->setEnabled(idle && session_ != nullptr);
    const bool havePath = idle && session_ && !session_->path().empty();
    play_->setEnabled(havePath);
    playback_->setEnabled(havePath);
}

} // namespace simox::viewer
