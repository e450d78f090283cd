// The descriptor that makes this library a visualization plugin named "osg".
#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugins/osg/osg_backend.hpp>

SIMOX_PLUGIN(simox::visualization::VisualizationBackend, simox::osgviz::OsgBackend, "osg",
             "OpenSceneGraph: offscreen rendering (EGL, else GLX pbuffer on Xvfb) and scene graphs for viewers");
