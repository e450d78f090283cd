#pragma once
// End effectors: pick one, open or close its actors, apply a preshape.

#include <VirtualRobot/VirtualRobot.h>

#include <QWidget>

#include <vector>

class QComboBox;
class QPushButton;

namespace simox::viewer
{

class LoadedModel;

class EndEffectorPanel : public QWidget
{
    Q_OBJECT

  public:
    explicit EndEffectorPanel(QWidget* parent = nullptr);

    /// Lists the end effectors of every robot of `model`.
    void setModel(const LoadedModel* model);
    VirtualRobot::EndEffectorPtr currentEndEffector() const;

    void openCurrent();
    /// closeActors() against the model's obstacles and objects; reports contacts, or the
    /// exception's message when closing is not possible.
    void closeCurrent();
    void applyPreshape(const QString& name);

  signals:
    /// The end effector's joints moved.
    void jointValuesChanged();
    void statusMessage(const QString& message);

  private:
    void showEndEffector(int index);

    QComboBox* endEffectors_;
    QComboBox* preshapes_;
    QPushButton* open_;
    QPushButton* close_;
    const LoadedModel* model_ = nullptr;
    std::vector<VirtualRobot::EndEffectorPtr> choices_;
};

} // namespace simox::viewer
