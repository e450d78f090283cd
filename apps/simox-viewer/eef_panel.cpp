#include "eef_panel.hpp"

#include "loaded_model.hpp"

#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Robot.h>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>

#include <exception>

namespace simox::viewer
{

EndEffectorPanel::EndEffectorPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QFormLayout(this);
    endEffectors_ = new QComboBox(this);
    endEffectors_->setObjectName("end-effectors");
    layout->addRow("End effector", endEffectors_);
    auto* buttons = new QHBoxLayout;
    open_ = new QPushButton("Open", this);
    open_->setObjectName("eef-open");
    close_ = new QPushButton("Close", this);
    close_->setObjectName("eef-close");
    buttons->addWidget(open_);
    buttons->addWidget(close_);
    layout->addRow(buttons);
    preshapes_ = new QComboBox(this);
    preshapes_->setObjectName("eef-preshapes");
    layout->addRow("Preshape", preshapes_);

    connect(endEffectors_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &EndEffectorPanel::showEndEffector);
    connect(open_, &QPushButton::clicked, this, &EndEffectorPanel::openCurrent);
    connect(close_, &QPushButton::clicked, this, &EndEffectorPanel::closeCurrent);
    connect(preshapes_, qOverload<int>(&QComboBox::activated), this,
            [this](int index) { applyPreshape(preshapes_->itemText(index)); });
    setModel(nullptr);
}

void EndEffectorPanel::setModel(const LoadedModel* model)
{
    model_ = model;
    choices_.clear();
    {
        const QSignalBlocker blocker(endEffectors_);
        endEffectors_->clear();
        if (model)
        {
            for (const auto& robot : model->robots())
            {
                for (const auto& eef : robot->getEndEffectors())
                {
                    choices_.push_back(eef);
                    endEffectors_->addItem(
                        QString::fromStdString(robot->getName() + ": " + eef->getName()));
                }
            }
        }
    }
    showEndEffector(choices_.empty() ? -1 : 0);
}

VirtualRobot::EndEffectorPtr EndEffectorPanel::currentEndEffector() const
{
    const int index = endEffectors_->currentIndex();
    return index >= 0 && index < static_cast<int>(choices_.size())
               ? choices_[static_cast<std::size_t>(index)]
               : nullptr;
}

void EndEffectorPanel::showEndEffector(int)
{
    const auto eef = currentEndEffector();
    preshapes_->clear();
    if (eef)
    {
        for (const auto& name : eef->getPreshapeNames())
            preshapes_->addItem(QString::fromStdString(name));
    }
    open_->setEnabled(eef != nullptr);
    close_->setEnabled(eef != nullptr);
    preshapes_->setEnabled(eef && preshapes_->count() > 0);
}

void EndEffectorPanel::openCurrent()
{
    if (const auto eef = currentEndEffector())
    {
        eef->openActors();
        emit jointValuesChanged();
        emit statusMessage(QString::fromStdString(eef->getName() + ": opened"));
    }
}

void EndEffectorPanel::closeCurrent()
{
    const auto eef = currentEndEffector();
    if (!eef || !model_)
        return;
    try
    {
        const auto contacts = eef->closeActors(model_->closingObstacles());
        emit jointValuesChanged();
        emit statusMessage(QString::fromStdString(eef->getName()) +
                           QString(": closed, %1 contact(s)").arg(contacts.size()));
    }
    catch (const std::exception& e)
    {
        // Closing may be unavailable (no collision backend); the hand stays as it was.
        emit jointValuesChanged();
        emit statusMessage(QString::fromStdString(eef->getName() + ": cannot close: " + e.what()));
    }
}

void EndEffectorPanel::applyPreshape(const QString& name)
{
    const auto eef = currentEndEffector();
    if (!eef)
        return;
    if (eef->setPreshape(name.toStdString()))
    {
        emit jointValuesChanged();
        emit statusMessage(QString::fromStdString(eef->getName()) + ": preshape " + name);
    }
    else
        emit statusMessage(QString::fromStdString(eef->getName()) + ": no preshape " + name);
}

} // namespace simox::viewer
