package io.github.cnl.reach;

/**
 * How goals are reached through a local Jacobian: the open loop's damping, starts and trust in
 * the Jacobian, and the closed loop's attempts. Immutable, validated by {@link #builder()} and by the canonical
 * constructor alike.
 *
 * @param damping λ &ge; 0, length units: the damped least-squares step is
 *     Δθ = Jᵀ (J Jᵀ + μ² I)⁻¹ e with μ² = min(λ², λ |e|), e the error to correct
 * @param candidates K &ge; 1: how many stored situations nearest to the goal are tried as starts
 * @param errorScale r<sub>0</sub> &gt; 0, radians (+∞: the Jacobian is trusted fully): a
 *     Jacobian of support r (the joint-space radius of the data it was made of) is expected to miss
 *     the move it predicts by a fraction ρ = r / r<sub>0</sub>; each step is shortened by the factor
 *     that minimises the expected landing error under that uncertainty (see
 *     {@link JacobianExploitation})
 * @param attempts A &ge; 1: executions per goal in the closed loop (1: open loop)
 * @param tolerance the closed loop stops once a landing is within this fraction of the reachable
 *     diameter of the goal, finite and &ge; 0 (0: it always makes its A attempts)
 */
public record ReachSettings(double damping, int candidates, double errorScale, int attempts, double tolerance) {

    /** The default damping λ, length units. */
    public static final double DEFAULT_DAMPING = 3;
    /** The default number of starts tried. */
    public static final int DEFAULT_CANDIDATES = 3;
    /** The default error scale r<sub>0</sub>, radians. */
    public static final double DEFAULT_ERROR_SCALE = 2.5;
    /** The default number of attempts: the open loop. */
    public static final int DEFAULT_ATTEMPTS = 1;

    /**
     * Validates every value; the messages name it and its accepted range.
     *
     * @param damping λ, finite and &ge; 0
     * @param candidates K &ge; 1
     * @param errorScale r<sub>0</sub> &gt; 0, +∞ allowed
     * @param attempts A &ge; 1
     * @param tolerance finite and &ge; 0
     * @throws IllegalArgumentException naming the first value out of its range
     */
    public ReachSettings {
        checkDamping(damping);
        checkCandidates(candidates);
        checkErrorScale(errorScale);
        checkAttempts(attempts);
        checkTolerance(tolerance);
    }

    /** {@return a builder holding the defaults} */
    public static Builder builder() {
        return new Builder();
    }

    /** {@return a builder holding these values} */
    public Builder toBuilder() {
        return new Builder().damping(damping).candidates(candidates).errorScale(errorScale).attempts(attempts)
                .tolerance(tolerance);
    }

    private static void checkDamping(double v) {
        if (!(v >= 0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException("damping must be finite and >= 0, got " + v);
        }
    }

    private static void checkCandidates(int v) {
        if (v < 1) {
            throw new IllegalArgumentException("candidates must be >= 1, got " + v);
        }
    }

    private static void checkErrorScale(double v) {
        if (!(v > 0)) {
            throw new IllegalArgumentException("errorScale must be > 0 (or +infinity to trust the Jacobian fully),"
                    + " got " + v);
        }
    }

    private static void checkAttempts(int v) {
        if (v < 1) {
            throw new IllegalArgumentException("attempts must be >= 1 (1 is the open loop), got " + v);
        }
    }

    private static void checkTolerance(double v) {
        if (!(v >= 0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException("tolerance must be finite and >= 0, got " + v);
        }
    }

    /**
     * Builds {@link ReachSettings}; each setter checks its argument at once and throws
     * {@link IllegalArgumentException} naming it, leaving the builder unchanged. Defaults: λ =
     * {@value ReachSettings#DEFAULT_DAMPING}, K = {@value ReachSettings#DEFAULT_CANDIDATES}, r<sub>0</sub> =
     * {@value ReachSettings#DEFAULT_ERROR_SCALE} rad, A = {@value ReachSettings#DEFAULT_ATTEMPTS},
     * tolerance 0.
     */
    public static final class Builder {
        private double damping = DEFAULT_DAMPING;
        private int candidates = DEFAULT_CANDIDATES;
        private double errorScale = DEFAULT_ERROR_SCALE;
        private int attempts = DEFAULT_ATTEMPTS;
        private double tolerance;

        private Builder() {
        }

        /**
         * {@return this builder}
         *
         * @param lambda λ, length units, finite and &ge; 0
         */
        public Builder damping(double lambda) {
            checkDamping(lambda);
            this.damping = lambda;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param k how many starts to try, &ge; 1
         */
        public Builder candidates(int k) {
            checkCandidates(k);
            this.candidates = k;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param radians r<sub>0</sub>, the support at which a Jacobian's expected relative error is 1;
         *     &gt; 0 (+∞: the Jacobian is trusted fully)
         */
        public Builder errorScale(double radians) {
            checkErrorScale(radians);
            this.errorScale = radians;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param count executions per goal, &ge; 1 (1: open loop)
         */
        public Builder attempts(int count) {
            checkAttempts(count);
            this.attempts = count;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param fraction the landing distance to the goal, as a fraction of the reachable diameter,
         *     at which the closed loop stops; finite and &ge; 0
         */
        public Builder tolerance(double fraction) {
            checkTolerance(fraction);
            this.tolerance = fraction;
            return this;
        }

        /** {@return the settings} */
        public ReachSettings build() {
            return new ReachSettings(damping, candidates, errorScale, attempts, tolerance);
        }
    }
}
