#pragma once
// Joint sliders for one RobotNodeSet at a time (a combo box picks the set).

#include <VirtualRobot/VirtualRobot.h>

#include <QWidget>

#include <vector>

class QComboBox;
class QGridLayout;
class QLabel;
class QSlider;

namespace simox::viewer
{

class LoadedModel;

class JointPanel : public QWidget
{
    Q_OBJECT

  public:
    /// Slider steps between a joint's limits.
    static constexpr int kSliderSteps = 1000;

    explicit JointPanel(QWidget* parent = nullptr);

    /// Lists the node sets of every robot of `model` (plus "all joints" per robot).
    void setModel(const LoadedModel* model);
    /// Picks the set shown by its combo box text ("DemoArm: Arm"); false when there is none.
    bool selectNodeSet(const QString& text);
    /// Moves the sliders to the joints' current values (after a preshape or a file load).
    void refreshFromRobots();

    /// The slider of a joint of the current set (object name "joint-slider:<node>"), or null.
    QSlider* sliderFor(const QString& nodeName) const;

  signals:
    /// A slider moved a joint.
    void jointValuesChanged();

  private:
    struct JointRow
    {
        VirtualRobot::RobotNodePtr node;
        QSlider* slider = nullptr;
        QLabel* value = nullptr;
        float lo = 0.0f;
        float hi = 0.0f;
    };
    struct NodeSetChoice
    {
        VirtualRobot::RobotPtr robot;
        std::vector<VirtualRobot::RobotNodePtr> joints;
    };

    void showNodeSet(int index);
    void sliderMoved(std::size_t row, int position);
    void updateRow(JointRow& row);

    QComboBox* nodeSets_;
    QWidget* sliderArea_;
    QGridLayout* sliderLayout_;
    std::vector<NodeSetChoice> choices_;
    std::vector<JointRow> rows_;
    bool updating_ = false;
};

} // namespace simox::viewer
