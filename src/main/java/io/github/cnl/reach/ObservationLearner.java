package io.github.cnl.reach;

/**
 * Something that learns from an observed situation of an arm: a posture and the position its end
 * effector was seen at. The training data and, in the closed loop, every executed posture are
 * given to each learner once, as one exogenous situation.
 */
interface ObservationLearner {

    /**
     * Learns one observed situation.
     *
     * @param posture the joint angles θ<sub>1</sub>..θ<sub>n</sub> in radians, finite (not modified)
     * @param position where the end effector was observed, d finite coordinates (not modified)
     * @throws IllegalArgumentException if a vector has the wrong length or a value that is not
     *     finite; nothing is learnt then
     */
    void learn(double[] posture, double[] position);
}
