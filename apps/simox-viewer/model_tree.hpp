#pragma once
// The tree of what is loaded: robots following their kinematic tree, obstacles, objects and
// their grasp sets.

#include <QTreeWidget>

namespace simox::viewer
{

class LoadedModel;

class ModelTree : public QTreeWidget
{
    Q_OBJECT

  public:
    explicit ModelTree(QWidget* parent = nullptr);

    /// Rebuilds the tree for `model` (null: empty).
    void setModel(const LoadedModel* model);
    /// Updates the joint value column after the joints moved.
    void refreshJointValues();

  signals:
    /// A line for the status bar about the item the user picked.
    void statusMessage(const QString& message);

  private:
    void reportSelection(QTreeWidgetItem* item);

    const LoadedModel* model_ = nullptr;
};

} // namespace simox::viewer
