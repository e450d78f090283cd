// The OSG twin of the manual's RRT workspace visualization: one child per drawn item, rebuilt
// below the same group after additions, and a picture that shows the trees.
#include <MotionPlanning/Visualization/OSGVisualization/OSGRrtWorkspaceVisualization.h>
#include <simox/plugins/osg/osg_backend.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/image.hpp>

#include "planning_pictures_support.hpp"

#include <osg/Group>

#include <gtest/gtest.h>

TEST(OSGRrtWorkspaceVisualization, TreesPathAndConfigurationBecomeChildrenAndPixels)
{
    simox::test::PlannedArm planned = simox::test::planDemoArm();
    auto w = std::make_shared<Saba::OSGRrtWorkspaceVisualization>(planned.robot, planned.cspace, "TCP");
    ASSERT_TRUE(w->addTree(planned.tree));
    ASSERT_TRUE(w->addTree(planned.tree2));
    ASSERT_TRUE(w->addCSpacePath(planned.solution));
    ASSERT_TRUE(w->addConfiguration(planned.start, Saba::RrtWorkspaceVisualization::eGreen, 3.0f));
    osg::ref_ptr<osg::Node> node = w->getOSGVisualization();
    ASSERT_TRUE(node);
    const simox::visualization::DrawList& list = w->getDrawList();
    ASSERT_NE(node->asGroup(), nullptr);
    EXPECT_EQ(node->asGroup()->getNumChildren(), list.points.size() + list.lines.size());

    w->addConfiguration(planned.goal);
    EXPECT_EQ(w->getOSGVisualization(), node.get());
    EXPECT_EQ(node->asGroup()->getNumChildren(), list.points.size() + list.lines.size());

    // The same list through the osg backend: not blank.
    simox::osgviz::OsgBackend backend;
    simox::visualization::Image image;
    try
    {
        image = backend.render(list, simox::visualization::frameBox(simox::visualization::bounds(list), 4.0 / 3.0),
                               {160, 120});
    }
    catch (const simox::Exception& e)
    {
        if (std::string(e.what()).find("no offscreen OpenGL context") != std::string::npos)
            GTEST_SKIP() << e.what();
        throw;
    }
    EXPECT_GT(simox::visualization::coverage(image, {1.0f, 1.0f, 1.0f, 1.0f}), 0.005);
}
