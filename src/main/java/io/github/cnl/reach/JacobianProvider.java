package io.github.cnl.reach;

import java.util.Optional;

/**
 * Where the reaching methods get the Jacobian of the forward model θ → x from: the exact one of
 * the arm ({@link ExactJacobian}, for tests), a local fit over the stored situations
 * ({@link SampleJacobian}, the reference), the context agents of a learnt forward model
 * ({@link ContextJacobian}) or a serial chain's structure fitted to the stored situations
 * ({@link ChainJacobian}). An instance is used by one thread at a time.
 */
public interface JacobianProvider {

    /** {@return the number of joints n of the postures it answers for} */
    int joints();

    /** {@return the number of task coordinates d} */
    int taskDimension();

    /**
     * {@return the Jacobian at that posture and the radius of the data it comes from}
     *
     * @param posture n finite joint angles in radians (not modified)
     * @throws IllegalArgumentException if the posture is malformed
     * @throws IllegalStateException if the provider has no data yet
     */
    LocalJacobian at(double[] posture);

    /**
     * {@return where its model puts the end effector at a posture, if it holds a model of the whole
     *     joint space (its Jacobians then have support 0); empty by default}
     *
     * @param posture n finite joint angles in radians (not modified)
     * @throws IllegalArgumentException if the posture is malformed
     * @throws IllegalStateException if the provider has no data yet
     */
    default Optional<double[]> position(double[] posture) {
        return Optional.empty();
    }
}
