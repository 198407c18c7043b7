#pragma once
/// \file DiskLabel.h
/// Robot labels. Numbers on disk robots, as in the paper's figures: the label
/// lies on the disk's top face so that it turns and moves with the disk and
/// reads from above, the way planar problems are looked at. Every other
/// robot gets a tag with its name that faces the screen above its body.

#include <osg/BoundingSphere>
#include <osg/Node>
#include <osg/Vec4f>

#include <string>

#include "scene/Scene.h"

namespace mex {

/// The label of robot \p index of a scene: the digits its name ends in
/// ("disk3" -> "3"), or else its number counted from 1.
std::string robotLabel(const Robot& robot, int index);

/// The disk a robot model is drawn as, if it is one: a single-link model whose
/// link shows exactly one disk shape (scene disks; a sphere proxy is not one).
const Shape* diskShape(const RobotModel& model);

/// A node drawing \p text on the top face of \p disk (in the disk's link
/// frame), dark on a light disk colour \p diskColor and white on a dark one.
osg::ref_ptr<osg::Node> diskLabel(const Shape& disk, const std::string& text,
                                  const osg::Vec4f& diskColor);

/// A tag reading \p text in \p color (outlined in black, so that it reads on
/// any background), a fixed size on the screen, facing it, just above
/// \p body (the bounds of the link it is attached to, in that link's frame).
osg::ref_ptr<osg::Node> robotTag(const std::string& text, const osg::Vec4f& color,
                                 const osg::BoundingSphere& body);

}  // namespace mex
