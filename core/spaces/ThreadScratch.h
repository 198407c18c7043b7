#pragma once
/// \file ThreadScratch.h
/// The scratch states that LevelContext keeps per thread (LevelContext.cpp)
/// hold a reference to their level's state space, so a thread's last one
/// may free the space as the thread's own objects are destroyed. A QThread's
/// wait() returns before that happens: at program exit it raced OMPL's own
/// static registry of state spaces (test_explorer_worker crashed in
/// StateSpace::~StateSpace under load). A thread that may outlive its
/// owner's wait for it releases them first.

namespace mex {

/// Frees the calling thread's scratch states and drops their spaces (the
/// level contexts' and the motion validators').
void releaseThreadScratch();
/// The motion validators' part of releaseThreadScratch() (MotionValidator.cpp).
void releaseValidatorScratch();

}  // namespace mex
