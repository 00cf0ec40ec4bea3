/**
 * Reaching goals through learnt Jacobians, in the open loop and in the closed loop a robot would
 * run, for an arm of n joints in a task space of d = 2 or 3 coordinates
 * ({@link io.github.cnl.tasks.arm.ArmKinematics}).
 *
 * <ul>
 *   <li>{@link io.github.cnl.reach.SampleStore}: the situations actually observed (posture,
 *       position); the starts of every reach are taken from it, anchored at their exact positions.</li>
 *   <li>{@link io.github.cnl.reach.ForwardModel}: the forward model θ → x learnt by context
 *       agents (one learner of d outputs), whose contexts
 *       ({@link io.github.cnl.reach.ContextCloud}) give local Jacobians.</li>
 *   <li>{@link io.github.cnl.reach.JacobianProvider}: where a Jacobian comes from: the arm's
 *       exact one ({@link io.github.cnl.reach.ExactJacobian}, for tests), a local fit over the
 *       stored situations ({@link io.github.cnl.reach.SampleJacobian}, the reference) or the
 *       contexts of the forward model ({@link io.github.cnl.reach.ContextJacobian}).</li>
 *   <li>{@link io.github.cnl.reach.JacobianExploitation}: the open loop: damped least squares
 *       from the best of K starts, shortened to what the data support.</li>
 *   <li>{@link io.github.cnl.reach.ClosedLoop}: execute, observe, learn, correct the Jacobian by
 *       a multi-secant update, start again from the best observed posture; its results are
 *       {@link io.github.cnl.reach.ReachResult}s.</li>
 *   <li>{@link io.github.cnl.reach.ReachableSet}: what a goal outside the arm's reach is
 *       replaced by, the nearest reachable point: {@link io.github.cnl.reach.ReachableShell}
 *       for a planar arm, {@link io.github.cnl.reach.SpatialReachableSet} for the 3-D arm.</li>
 *   <li>{@link io.github.cnl.reach.InverseLearner}: the paper's inverse model, learning every
 *       execution too; {@link io.github.cnl.reach.Reacher} puts the parts together.</li>
 * </ul>
 *
 * <p>Angles are in radians, positions in the arm's length unit, goal errors in fractions of the
 * reachable diameter. Instances are used by one thread at a time.
 */
package io.github.cnl.reach;
