/**
 * The inverse kinematics case study of the paper (docs/SPECIFICATION.md §11) and its 3-D counterpart. Arms of
 * revolute joints and their forward models ({@link io.github.cnl.tasks.arm.ArmKinematics}): the
 * planar arm ({@link io.github.cnl.tasks.arm.PlanarArm}) and the spatial arm
 * ({@link io.github.cnl.tasks.arm.SpatialArm}); the regions they reach and the goals drawn in them
 * ({@link io.github.cnl.tasks.arm.ReachableZone}, {@link io.github.cnl.tasks.arm.SpatialReach}); the
 * random exploration of postures ({@link io.github.cnl.tasks.arm.Exploration}); both arms as a
 * learning task ({@link io.github.cnl.tasks.arm.ArmTask}); the goal error E<sub>T</sub>
 * ({@link io.github.cnl.tasks.arm.GoalError}); and the planar study's experience in its own terms
 * ({@link io.github.cnl.tasks.arm.LearningExperience}, over the task-generic
 * {@link io.github.cnl.tasks.Experience}).
 *
 * <p>Angles are in radians everywhere in this package except in the learner's perceptions and
 * outputs, whose unit the task declares ({@link io.github.cnl.tasks.arm.AngleUnit}).
 */
package io.github.cnl.tasks.arm;
