package io.github.cnl.reach;

/**
 * The answer of the Jacobian exploitation for a goal: the stored situation it starts from, the
 * Jacobian there, and the posture it proposes.
 *
 * @param anchor the index, in the sample store, of the start
 * @param anchorPosture the start's posture, radians (a defensive copy)
 * @param anchorPosition the start's observed position (a defensive copy)
 * @param jacobian the Jacobian at the start
 * @param posture the proposed posture, start + Δθ, radians (a defensive copy)
 * @param predicted where the linear model "start + J Δθ" expects it to land (a defensive copy)
 * @param shrink the factor α in [0, 1] the damped step was multiplied by
 * @param expectedError the landing error expected under the Jacobian's uncertainty, length units
 */
record ReachPlan(int anchor, double[] anchorPosture, double[] anchorPosition, LocalJacobian jacobian,
        double[] posture, double[] predicted, double shrink, double expectedError) {

    /**
     * Copies the arrays.
     *
     * @param anchor the index of the start in the sample store
     * @param anchorPosture the start's posture (copied)
     * @param anchorPosition the start's observed position (copied)
     * @param jacobian the Jacobian at the start
     * @param posture the proposed posture (copied)
     * @param predicted the expected landing (copied)
     * @param shrink the factor the damped step was multiplied by
     * @param expectedError the expected landing error
     */
    public ReachPlan {
        anchorPosture = anchorPosture.clone();
        anchorPosition = anchorPosition.clone();
        java.util.Objects.requireNonNull(jacobian, "jacobian");
        posture = posture.clone();
        predicted = predicted.clone();
    }

    /** @return a copy of the start's posture */
    @Override
    public double[] anchorPosture() {
        return anchorPosture.clone();
    }

    /** @return a copy of the start's observed position */
    @Override
    public double[] anchorPosition() {
        return anchorPosition.clone();
    }

    /** @return a copy of the proposed posture */
    @Override
    public double[] posture() {
        return posture.clone();
    }

    /** @return a copy of the expected landing */
    @Override
    public double[] predicted() {
        return predicted.clone();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ReachPlan p && anchor == p.anchor && Double.compare(shrink, p.shrink) == 0
                && Double.compare(expectedError, p.expectedError) == 0
                && java.util.Arrays.equals(anchorPosture, p.anchorPosture)
                && java.util.Arrays.equals(anchorPosition, p.anchorPosition) && jacobian.equals(p.jacobian)
                && java.util.Arrays.equals(posture, p.posture) && java.util.Arrays.equals(predicted, p.predicted);
    }

    @Override
    public int hashCode() {
        int h = 31 * anchor + Double.hashCode(shrink);
        h = 31 * h + java.util.Arrays.hashCode(posture);
        return 31 * h + jacobian.hashCode();
    }

    @Override
    public String toString() {
        return "ReachPlan[anchor=" + anchor + ", posture=" + java.util.Arrays.toString(posture) + ", predicted="
                + java.util.Arrays.toString(predicted) + ", shrink=" + shrink + ", expectedError=" + expectedError + "]";
    }
}
