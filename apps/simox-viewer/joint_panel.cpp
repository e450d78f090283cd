#include "joint_panel.hpp"

#include "loaded_model.hpp"

#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace simox::viewer
{

namespace
{

std::vector<VirtualRobot::RobotNodePtr>
jointsOf(const std::vector<VirtualRobot::RobotNodePtr>& nodes)
{
    std::vector<VirtualRobot::RobotNodePtr> joints;
    std::copy_if(nodes.begin(), nodes.end(), std::back_inserter(joints),
                 [](const auto& n) { return n->isJoint(); });
    return joints;
}

} // namespace

JointPanel::JointPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    nodeSets_ = new QComboBox(this);
    nodeSets_->setObjectName("node-sets");
    layout->addWidget(nodeSets_);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    sliderArea_ = new QWidget(scroll);
    sliderLayout_ = new QGridLayout(sliderArea_);
    sliderLayout_->setAlignment(Qt::AlignTop);
    scroll->setWidget(sliderArea_);
    layout->addWidget(scroll, 1);
    connect(nodeSets_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &JointPanel::showNodeSet);
}

void JointPanel::setModel(const LoadedModel* model)
{
    choices_.clear();
    {
        const QSignalBlocker blocker(nodeSets_);
        nodeSets_->clear();
        if (model)
        {
            for (const auto& robot : model->robots())
            {
                for (const auto& set : robot->getRobotNodeSets())
                {
                    choices_.push_back({robot, jointsOf(set->getAllRobotNodes())});
                    nodeSets_->addItem(
                        QString::fromStdString(robot->getName() + ": " + set->getName()));
                }
                choices_.push_back({robot, jointsOf(robot->getRobotNodes())});
                nodeSets_->addItem(QString::fromStdString(robot->getName() + ": all joints"));
            }
        }
    }
    showNodeSet(choices_.empty() ? -1 : 0);
}

bool JointPanel::selectNodeSet(const QString& text)
{
    const int index = nodeSets_->findText(text);
    if (index < 0)
        return false;
    nodeSets_->setCurrentIndex(index);
    return true;
}

void JointPanel::showNodeSet(int index)
{
    rows_.clear();
    while (QLayoutItem* item = sliderLayout_->takeAt(0))
    {
        delete item->widget();
        delete item;
    }
    if (index < 0 || index >= static_cast<int>(choices_.size()))
        return;
    for (const auto& node : choices_[static_cast<std::size_t>(index)].joints)
    {
        JointRow row;
        row.node = node;
        // Limitless joints turn once around.
        row.lo = node->isLimitless() ? static_cast<float>(-M_PI) : node->getJointLimitLo();
        row.hi = node->isLimitless() ? static_cast<float>(M_PI) : node->getJointLimitHi();
        const int line = static_cast<int>(rows_.size());
        sliderLayout_->addWidget(new QLabel(QString::fromStdString(node->getName()), sliderArea_),
                                 line, 0);
        row.slider = new QSlider(Qt::Horizontal, sliderArea_);
        row.slider->setObjectName(QString::fromStdString("joint-slider:" + node->getName()));
        row.slider->setRange(0, kSliderSteps);
        row.slider->setMinimumWidth(120);
        sliderLayout_->addWidget(row.slider, line, 1);
        row.value = new QLabel(sliderArea_);
        row.value->setMinimumWidth(70);
        sliderLayout_->addWidget(row.value, line, 2);
        const std::size_t rowIndex = rows_.size();
        connect(row.slider, &QSlider::valueChanged, this,
                [this, rowIndex](int position) { sliderMoved(rowIndex, position); });
        rows_.push_back(row);
    }
    refreshFromRobots();
}

void JointPanel::refreshFromRobots()
{
    updating_ = true;
    for (auto& row : rows_)
        updateRow(row);
    updating_ = false;
}

void JointPanel::updateRow(JointRow& row)
{
    const float value = row.node->getJointValue();
    const float span = row.hi - row.lo;
    const int position =
        span > 0.0f ? static_cast<int>(std::lround((value - row.lo) / span * kSliderSteps)) : 0;
    row.slider->setValue(std::clamp(position, 0, kSliderSteps));
    row.value->setText(QString::number(static_cast<double>(value), 'f', 3) +
                       (row.node->isTranslationalJoint() ? " mm" : " rad"));
}

void JointPanel::sliderMoved(std::size_t rowIndex, int position)
{
    if (updating_)
        return;
    JointRow& row = rows_.at(rowIndex);
    const float value = row.lo + (row.hi - row.lo) * static_cast<float>(position) / kSliderSteps;
    row.node->setJointValue(value);
    updating_ = true;
    updateRow(row);
    updating_ = false;
    emit jointValuesChanged();
}

QSlider* JointPanel::sliderFor(const QString& nodeName) const
{
    return sliderArea_->findChild<QSlider*>("joint-slider:" + nodeName);
}

} // namespace simox::viewer
