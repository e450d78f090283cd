#pragma once
// Which grasp sets of the objects to draw, and whether to draw the hand at each grasp.

#include "view_settings.hpp"

#include <QWidget>

class QCheckBox;
class QComboBox;

namespace simox::viewer
{

class LoadedModel;

class GraspPanel : public QWidget
{
    Q_OBJECT

  public:
    explicit GraspPanel(QWidget* parent = nullptr);

    /// Lists the model's grasp sets; keeps `settings`' choice when it is still valid.
    void setModel(const LoadedModel* model, const ViewSettings& settings);

  signals:
    /// ViewSettings::graspSet and showHand as the user chose them.
    void selectionChanged(int graspSet, bool showHand);

  private:
    void emitSelection();

    QComboBox* graspSets_;
    QCheckBox* showHand_;
};

} // namespace simox::viewer
