/**
 * The inverse kinematics case study of the paper (docs/SPECIFICATION.md §11): planar arms of revolute joints
 * and their forward model ({@link io.github.cnl.tasks.arm.PlanarArm}), the reachable zone and the goals
 * drawn in it ({@link io.github.cnl.tasks.arm.ReachableZone}), the random exploration of postures
 * ({@link io.github.cnl.tasks.arm.Exploration}), the mapping between a posture and a learner's
 * perceptions and oracle ({@link io.github.cnl.tasks.arm.InverseKinematicsTask}), the goal error
 * E<sub>T</sub> ({@link io.github.cnl.tasks.arm.GoalError}) and one learning experience of the protocol
 * ({@link io.github.cnl.tasks.arm.LearningExperience}).
 *
 * <p>Angles are in radians everywhere in this package except in the learner's perceptions and
 * oracle, whose unit the task declares ({@link io.github.cnl.tasks.arm.AngleUnit}).
 */
package io.github.cnl.tasks.arm;
