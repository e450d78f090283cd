#pragma once
// Simox's header of the raw wrench-space measure; the class lives beside its normalised sibling.
#include <GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.h>
