#include "grasp_panel.hpp"

#include "loaded_model.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QVBoxLayout>

namespace simox::viewer
{

GraspPanel::GraspPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    graspSets_ = new QComboBox(this);
    graspSets_->setObjectName("grasp-sets");
    layout->addWidget(graspSets_);
    showHand_ = new QCheckBox("Show the hand at each grasp", this);
    showHand_->setObjectName("grasp-show-hand");
    showHand_->setToolTip("Needs the robot the grasp set is made for (e.g. in a scene)");
    layout->addWidget(showHand_);
    connect(graspSets_, qOverload<int>(&QComboBox::activated), this, &GraspPanel::emitSelection);
    connect(showHand_, &QCheckBox::toggled, this, &GraspPanel::emitSelection);
    setModel(nullptr, {});
}

void GraspPanel::setModel(const LoadedModel* model, const ViewSettings& settings)
{
    const QSignalBlocker blockSets(graspSets_);
    const QSignalBlocker blockHand(showHand_);
    graspSets_->clear();
    graspSets_->addItem("No grasps", ViewSettings::kNoGraspSets);
    const int sets = model ? static_cast<int>(model->graspSets().size()) : 0;
    if (sets > 0)
    {
        graspSets_->addItem("All grasp sets", ViewSettings::kAllGraspSets);
        int index = 0;
        for (const auto& entry : model->graspSets())
            graspSets_->addItem(QString::fromStdString(entry.label()), index++);
    }
    const int current = graspSets_->findData(settings.graspSet < sets ? settings.graspSet
                                                                      : ViewSettings::kNoGraspSets);
    graspSets_->setCurrentIndex(current < 0 ? 0 : current);
    showHand_->setChecked(settings.showHand);
    setEnabled(sets > 0);
}

void GraspPanel::emitSelection()
{
    emit selectionChanged(graspSets_->currentData().toInt(), showHand_->isChecked());
}

} // namespace simox::viewer
