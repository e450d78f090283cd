#include "model_tree.hpp"

#include "loaded_model.hpp"

#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>

#include <QHeaderView>

#include <functional>

namespace simox::viewer
{

namespace
{

// Item data: the robot index and the node name, so a click can report the joint.
constexpr int kRobotRole = Qt::UserRole;
constexpr int kNodeRole = Qt::UserRole + 1;

QString jointText(const VirtualRobot::RobotNode& node)
{
    if (!node.isJoint())
        return {};
    return QString::number(static_cast<double>(node.getJointValue()), 'f', 3) +
           (node.isTranslationalJoint() ? " mm" : " rad");
}

} // namespace

ModelTree::ModelTree(QWidget* parent) : QTreeWidget(parent)
{
    setColumnCount(2);
    setHeaderLabels({"Name", "Joint value"});
    header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    connect(this, &QTreeWidget::currentItemChanged, this,
            [this](QTreeWidgetItem* current, QTreeWidgetItem*) { reportSelection(current); });
}

void ModelTree::setModel(const LoadedModel* model)
{
    model_ = model;
    clear();
    if (!model)
        return;
    for (std::size_t r = 0; r < model->robots().size(); ++r)
    {
        const VirtualRobot::RobotPtr& robot = model->robots()[r];
        auto* robotItem =
            new QTreeWidgetItem(this, {QString::fromStdString(robot->getName() + " (robot)")});
        // The kinematic tree: each node below its parent.
        std::function<void(QTreeWidgetItem*, const VirtualRobot::RobotNodePtr&)> addNode =
            [&](QTreeWidgetItem* parentItem, const VirtualRobot::RobotNodePtr& node)
        {
            auto* item = new QTreeWidgetItem(
                parentItem, {QString::fromStdString(node->getName()), jointText(*node)});
            item->setData(0, kRobotRole, static_cast<int>(r));
            item->setData(0, kNodeRole, QString::fromStdString(node->getName()));
            for (const auto& child : node->getChildren())
                addNode(item, child);
        };
        if (const VirtualRobot::RobotNodePtr root = robot->getRootNode())
            addNode(robotItem, root);
        robotItem->setExpanded(true);
    }
    for (const auto& obstacle : model->obstacles())
        new QTreeWidgetItem(this, {QString::fromStdString(obstacle->getName() + " (obstacle)")});
    for (const auto& object : model->manipulationObjects())
    {
        auto* objectItem =
            new QTreeWidgetItem(this, {QString::fromStdString(object->getName() + " (object)")});
        for (const auto& set : object->getGraspSets())
        {
            auto* setItem = new QTreeWidgetItem(
                objectItem, {QString::fromStdString("grasp set " + set->getName())});
            for (const auto& grasp : set->getGrasps())
                new QTreeWidgetItem(setItem, {QString::fromStdString(grasp->getName())});
        }
    }
    expandToDepth(2);
}

void ModelTree::refreshJointValues()
{
    if (!model_)
        return;
    for (QTreeWidgetItemIterator it(this); *it; ++it)
    {
        const QVariant robotIndex = (*it)->data(0, kRobotRole);
        if (!robotIndex.isValid())
            continue;
        const auto& robot = model_->robots().at(static_cast<std::size_t>(robotIndex.toInt()));
        if (const auto node =
                robot->getRobotNode((*it)->data(0, kNodeRole).toString().toStdString()))
            (*it)->setText(1, jointText(*node));
    }
}

void ModelTree::reportSelection(QTreeWidgetItem* item)
{
    if (!item || !model_ || !item->data(0, kRobotRole).isValid())
        return;
    const auto& robot =
        model_->robots().at(static_cast<std::size_t>(item->data(0, kRobotRole).toInt()));
    const auto node = robot->getRobotNode(item->data(0, kNodeRole).toString().toStdString());
    if (!node)
        return;
    const Eigen::Vector3f p = node->getGlobalPose().block<3, 1>(0, 3);
    QString message = QString::fromStdString(robot->getName() + "/" + node->getName()) +
                      QString(": at (%1, %2, %3) mm")
                          .arg(p.x(), 0, 'f', 1)
                          .arg(p.y(), 0, 'f', 1)
                          .arg(p.z(), 0, 'f', 1);
    if (node->isJoint())
        message += QString(", value %1 in [%2, %3]")
                       .arg(static_cast<double>(node->getJointValue()), 0, 'f', 3)
                       .arg(static_cast<double>(node->getJointLimitLo()), 0, 'f', 3)
                       .arg(static_cast<double>(node->getJointLimitHi()), 0, 'f', 3);
    emit statusMessage(message);
}

} // namespace simox::viewer
