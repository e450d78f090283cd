#include "grasp_planning_panel.hpp"

#include "loaded_model.hpp"

#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Visualization/SceneDrawing.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/plugin/config.hpp>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <exception>

namespace simox::viewer
{

GraspPlanningPanel::GraspPlanningPanel(QWidget* parent) : QWidget(parent)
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
    objects_ = combo("grasp-planning-object");
    form->addRow("Object", objects_);
    auto* eefRow = new QHBoxLayout;
    endEffectors_ = combo("grasp-planning-eef");
    eefRow->addWidget(endEffectors_, 1);
    loadHand_ = new QPushButton("Load hand...", this);
    loadHand_->setObjectName("grasp-planning-load-hand");
    loadHand_->setToolTip("A robot or hand file to grasp with, beside the loaded model");
    eefRow->addWidget(loadHand_);
    form->addRow("End effector", eefRow);
    preshapes_ = combo("grasp-planning-preshape");
    form->addRow("Preshape", preshapes_);
    count_ = new QSpinBox(this);
    count_->setObjectName("grasp-planning-count");
    count_->setRange(1, 1000);
    count_->setValue(10);
    form->addRow("Grasps", count_);
    timeLimit_ = new QDoubleSpinBox(this);
    timeLimit_->setObjectName("grasp-planning-time-limit");
    timeLimit_->setRange(0.1, 600.0);
    timeLimit_->setValue(10.0);
    timeLimit_->setSuffix(" s");
    form->addRow("Time limit", timeLimit_);
    seed_ = new QSpinBox(this);
    seed_->setObjectName("grasp-planning-seed");
    seed_->setRange(0, 1000000000);
    form->addRow("Seed", seed_);

    plan_ = new QPushButton("Plan grasps", this);
    plan_->setObjectName("grasp-planning-plan");
    layout->addWidget(plan_);
    statusLabel_ = new QLabel(this);
    statusLabel_->setObjectName("grasp-planning-status");
    statusLabel_->setWordWrap(true);
    layout->addWidget(statusLabel_);
    auto* stepRow = new QHBoxLayout;
    previous_ = new QPushButton("Previous", this);
    previous_->setObjectName("grasp-planning-previous");
    next_ = new QPushButton("Next", this);
    next_->setObjectName("grasp-planning-next");
    stepRow->addWidget(previous_);
    stepRow->addWidget(next_);
    layout->addLayout(stepRow);
    graspLabel_ = new QLabel(this);
    graspLabel_->setObjectName("grasp-planning-grasp");
    graspLabel_->setWordWrap(true);
    layout->addWidget(graspLabel_);
    layout->addStretch(1);

    connect(objects_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { makeSession(); });
    connect(endEffectors_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { makeSession(); });
    connect(loadHand_, &QPushButton::clicked, this,
            [this]
            {
                const QString file = QFileDialog::getOpenFileName(
                    this, "Load a hand or robot", QString(), "Simox robots (*.xml);;All files (*)");
                if (file.isEmpty())
                    return;
                try
                {
                    loadHand(file.toStdString());
                }
                catch (const std::exception& e)
                {
                    QMessageBox::warning(this, "Cannot load the hand", QString::fromStdString(e.what()));
                }
            });
    connect(plan_, &QPushButton::clicked, this,
            [this]
            {
                if (isPlanning())
                    task_.requestCancel(); // the button says Stop while planning
                else
                    startPlan();
            });
    connect(previous_, &QPushButton::clicked, this, [this] { showGrasp(shown_ - 1); });
    connect(next_, &QPushButton::clicked, this, [this] { showGrasp(shown_ + 1); });
    setModel(nullptr);
}

GraspPlanningPanel::~GraspPlanningPanel()
{
    stopWorker();
}

void GraspPlanningPanel::stopWorker()
{
    task_.stop();
}

void GraspPlanningPanel::setConfig(const plugin::Config& config)
{
    config_ = config;
    makeSession();
}

void GraspPlanningPanel::setModel(const LoadedModel* model)
{
    stopWorker();
    model_ = model;
    fillChoices();
}

void GraspPlanningPanel::loadHand(const std::string& file)
{
    VirtualRobot::RobotPtr hand =
        VirtualRobot::RobotIO::loadRobot(file, VirtualRobot::RobotIO::eCollisionModel);
    stopWorker();
    loadedHand_ = hand;
    fillChoices();
    // Choose the loaded hand's first end effector.
    const int robotIndex = static_cast<int>(robots().size()) - 1;
    for (int i = 0; i < endEffectors_->count(); ++i)
        if (endEffectors_->itemData(i).toList().value(0).toInt() == robotIndex)
        {
            endEffectors_->setCurrentIndex(i);
            break;
        }
    emit graspChanged();
}

std::vector<VirtualRobot::RobotPtr> GraspPlanningPanel::robots() const
{
    std::vector<VirtualRobot::RobotPtr> all;
    if (model_)
        all = model_->robots();
    if (loadedHand_)
        all.push_back(loadedHand_);
    return all;
}

std::vector<VirtualRobot::SceneObjectPtr> GraspPlanningPanel::objects() const
{
    std::vector<VirtualRobot::SceneObjectPtr> all;
    if (!model_)
        return all;
    for (const auto& o : model_->manipulationObjects())
        all.push_back(o);
    for (const auto& o : model_->obstacles())
        all.push_back(o);
    return all;
}

void GraspPlanningPanel::fillChoices()
{
    {
        const QSignalBlocker a(objects_), b(endEffectors_);
        const QString object = objects_->currentText(), eef = endEffectors_->currentText();
        objects_->clear();
        for (const auto& o : objects())
            objects_->addItem(QString::fromStdString(o->getName()));
        endEffectors_->clear();
        const std::vector<VirtualRobot::RobotPtr> all = robots();
        for (std::size_t r = 0; r < all.size(); ++r)
            for (const auto& e : all[r]->getEndEffectors())
                endEffectors_->addItem(
                    QString::fromStdString(all[r]->getName() + ": " + e->getName()),
                    QVariantList{static_cast<int>(r), QString::fromStdString(e->getName())});
        objects_->setCurrentIndex(std::max(0, objects_->findText(object)));
        endEffectors_->setCurrentIndex(std::max(0, endEffectors_->findText(eef)));
    }
    makeSession();
}

void GraspPlanningPanel::makeSession()
{
    stopWorker();
    const bool hadGrasp = shown_ >= 0;
    session_.reset();
    shown_ = -1;
    const int object = objects_->currentIndex();
    const int eef = endEffectors_->currentIndex();
    if (object < 0)
        showStatus(model_ ? "No object to grasp" : "Open an object or scene to plan grasps");
    else if (eef < 0)
        showStatus("No end effector: load a hand (or open a scene with a robot)");
    else
    {
        try
        {
            if (!config_)
                config_ = plugin::loadConfig(plugin::ConfigSearch::fromEnvironment());
            const QVariantList data = endEffectors_->currentData().toList();
            session_ = std::make_unique<GraspPlanningSession>(
                robots().at(static_cast<std::size_t>(data.value(0).toInt())),
                data.value(1).toString().toStdString(),
                objects().at(static_cast<std::size_t>(object)), *config_);
            showStatus(QString::fromStdString("Ready (" + session_->qualityMeasure() + ")"));
        }
        catch (const std::exception& e)
        {
            showStatus(QString("Cannot plan grasps: ") + e.what());
        }
    }
    {
        const QSignalBlocker blocker(preshapes_);
        // Keep the user's choice only if there was one: a list that held only "(open fully)"
        // (no hand yet) gives way to the hand's first preshape.
        const QString previous = preshapes_->count() > 1 ? preshapes_->currentText() : QString();
        preshapes_->clear();
        preshapes_->addItem("(open fully)", QString());
        if (session_)
            for (const std::string& p : session_->preshapes())
                preshapes_->addItem(QString::fromStdString(p), QString::fromStdString(p));
        int index = preshapes_->findText(previous);
        if (index < 0)
            index = preshapes_->count() > 1 ? 1 : 0; // the first preshape
        preshapes_->setCurrentIndex(index);
    }
    graspLabel_->setText(QString());
    syncEnabled();
    if (hadGrasp)
        emit graspChanged();
}

void GraspPlanningPanel::setPlanSettings(int count, double timeLimitSeconds, int seed)
{
    count_->setValue(count);
    timeLimit_->setValue(timeLimitSeconds);
    seed_->setValue(seed);
}

bool GraspPlanningPanel::startPlan()
{
    if (!session_ || isPlanning())
        return false;
    GraspPlanSettings settings;
    settings.count = static_cast<std::size_t>(count_->value());
    settings.timeLimitSeconds = timeLimit_->value();
    settings.seed = static_cast<std::uint64_t>(seed_->value());
    settings.preshape = preshapes_->currentData().toString().toStdString();
    if (shown_ >= 0)
    {
        shown_ = -1;
        graspLabel_->setText(QString());
        emit graspChanged();
    }
    session_->clearGrasps();
    showStatus(QString("Planning %1 grasps (at most %2 s)...").arg(settings.count).arg(settings.timeLimitSeconds));
    GraspPlanningSession* session = session_.get();
    const model::RobotData start = session->robot()->data();
    task_.start(
        this, [this, session, settings, start] { outcome_ = session->plan(settings, start, task_.cancelFlag()); },
        [this] { planFinished(); });
    syncEnabled();
    return true;
}

void GraspPlanningPanel::waitForPlan()
{
    planFinished();
}

void GraspPlanningPanel::planFinished()
{
    if (!task_.join())
        return;
    showStatus(QString::fromStdString(outcome_.summary()));
    syncEnabled();
    if (session_ && !session_->grasps().empty())
        showGrasp(0);
}

bool GraspPlanningPanel::showGrasp(int index)
{
    if (!session_ || isPlanning() || index < 0 ||
        index >= static_cast<int>(session_->grasps().size()))
        return false;
    shown_ = index;
    session_->showGrasp(static_cast<std::size_t>(index));
    graspLabel_->setText(graspText());
    syncEnabled();
    emit jointValuesChanged();
    emit graspChanged();
    return true;
}

QString GraspPlanningPanel::graspText() const
{
    if (!session_ || shown_ < 0)
        return QString();
    return QString::fromStdString(session_->describe(static_cast<std::size_t>(shown_)));
}

void GraspPlanningPanel::drawGrasp(simox::visualization::DrawList& list) const
{
    if (loadedHand_)
        simox::visualization::addRobot(list, *loadedHand_);
    if (session_ && shown_ >= 0)
        session_->drawGrasp(static_cast<std::size_t>(shown_), list);
}

void GraspPlanningPanel::showStatus(const QString& text)
{
    status_ = text;
    statusLabel_->setText(text);
    emit statusMessage(text);
}

void GraspPlanningPanel::syncEnabled()
{
    const bool idle = !isPlanning();
    for (QWidget* widget :
         std::initializer_list<QWidget*>{objects_, endEffectors_, loadHand_, preshapes_, count_,
                                         timeLimit_, seed_})
        widget->setEnabled(idle);
    plan_->setEnabled(session_ != nullptr);
    plan_->setText(idle ? "Plan grasps" : "Stop");
    const int grasps = session_ && idle ? static_cast<int>(session_->grasps().size()) : 0;
    previous_->setEnabled(grasps > 0 && shown_ > 0);
    next_->setEnabled(grasps > 0 && shown_ + 1 < grasps);
}

} // namespace simox::viewer
