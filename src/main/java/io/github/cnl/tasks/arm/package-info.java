/**
 * The inverse kinematics case study of the paper (docs/SPECIFICATION.md §11) and its 3-D counterpart. Arms of
 * revolute joints and their forward models ({@link io.github.cnl.tasks.arm.ArmKinematics}): the
 * planar arm ({@link io.github.cnl.tasks.arm.PlanarArm}) and the spatial arm
 * ({@link io.github.cnl.tasks.arm.SpatialArm}); the regions they reach and the goals drawn in them
 * ({@link io.github.cnl.tasks.arm.ReachableZone}, {@link io.github.cnl.tasks.arm.SpatialReach}); the
 * random exploration of postures ({@link io.github.cnl.tasks.arm.Exploration}); both arms as a
 * learning task ({@link io.github.cnl.tasks.arm.ArmTask}); the goal error E<sub>T</sub>
 * ({@link io.github.cnl.tasks.arm.GoalError}); and the inverse models of a comparison: the learner
 * set up as in the paper ({@link io.github.cnl.tasks.arm.LearnerInverseModel}), nearest neighbour and
 * damped least squares, trained on a {@link io.github.cnl.tasks.arm.TrainingSet}. The paper's
 * episode itself (1000 learning and 200 exploitation cycles, its CSV columns) is the command
 * line's ({@code cnl run}, {@code cnl sweep}); the task-generic {@link io.github.cnl.tasks.Protocol}
 * runs the same protocol on any task.
 *
 * <p>Angles are in radians everywhere in this package except in the learner's perceptions and
 * outputs, whose unit the task declares ({@link io.github.cnl.tasks.arm.AngleUnit}).
 */
package io.github.cnl.tasks.arm;
