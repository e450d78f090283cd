// The manual's 4.1.4 snippet with the Coin3D class: its scene graph holds one sphere per node and
// one line set per tree and path, and follows later additions under the same root.
#include <MotionPlanning/Visualization/CoinVisualization/CoinRrtWorkspaceVisualization.h>
#include <simox/plugins/coin/coin_runtime.hpp>

#include "planning_pictures_support.hpp"

#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSphere.h>

#include <gtest/gtest.h>

namespace
{

int countOf(SoNode* root, SoType type)
{
    std::lock_guard<std::mutex> lock(simox::coin::coinMutex());
    SoSearchAction search;
    search.setType(type);
    search.setInterest(SoSearchAction::ALL);
    search.setSearchingAll(TRUE);
    search.apply(root);
    return search.getPaths().getLength();
}

} // namespace

TEST(CoinRrtWorkspaceVisualization, TheManualsSnippetGivesSpheresAndLines)
{
    simox::test::PlannedArm planned = simox::test::planDemoArm();
    // As in the manual (4.1.4):
    Saba::CoinRrtWorkspaceVisualizationPtr w(
        new Saba::CoinRrtWorkspaceVisualization(planned.robot, planned.cspace, "TCP"));
    w->addTree(planned.tree);
    w->addTree(planned.tree2);
    w->addCSpacePath(planned.solution);
    w->addConfiguration(planned.start, Saba::CoinRrtWorkspaceVisualization::eGreen, 3.0f);
    SoSeparator* sep = w->getCoinVisualization();
    ASSERT_NE(sep, nullptr);
    const simox::visualization::DrawList& list = w->getDrawList();
    EXPECT_GT(sep->getNumChildren(), 0);
    EXPECT_EQ(countOf(sep, SoSphere::getClassTypeId()), static_cast<int>(list.points.size()));
    EXPECT_EQ(countOf(sep, SoLineSet::getClassTypeId()), static_cast<int>(list.lines.size()));

    // Added later: the same root, one more sphere.
    const int spheres = countOf(sep, SoSphere::getClassTypeId());
    w->addConfiguration(planned.goal, Saba::CoinRrtWorkspaceVisualization::eRed);
    EXPECT_EQ(w->getCoinVisualization(), sep);
    EXPECT_EQ(countOf(sep, SoSphere::getClassTypeId()), spheres + 1);
    w->reset();
    EXPECT_EQ(w->getCoinVisualization()->getNumChildren(), 0);
}
