package io.github.cnl.tasks;

/**
 * The protocol of an episode: how many exogenous learning situations the learner is given, how
 * many goals it is then asked for, and how many times each goal may be attempted. One attempt is
 * the paper's open loop (the answer is executed once, without correction); more attempts ask for a
 * closed loop, in which each executed answer is observed and learnt before the next attempt.
 * Immutable, validated by the canonical constructor and the builder alike.
 *
 * @param learningCycles the number of exogenous learning situations, at least 1
 * @param exploitationCycles the number of goals, at least 1
 * @param attempts the number of attempts per goal, at least 1 (1: open loop)
 */
public record Protocol(int learningCycles, int exploitationCycles, int attempts) {

    /** The paper's learning cycles. */
    public static final int PAPER_LEARNING_CYCLES = 1000;
    /** The paper's exploitation cycles. */
    public static final int PAPER_EXPLOITATION_CYCLES = 200;

    /**
     * Validates the counts.
     *
     * @param learningCycles the number of exogenous learning situations, at least 1
     * @param exploitationCycles the number of goals, at least 1
     * @param attempts the number of attempts per goal, at least 1 (1: open loop)
     * @throws IllegalArgumentException naming the first count out of range
     */
    public Protocol {
        checkLearningCycles(learningCycles);
        checkExploitationCycles(exploitationCycles);
        checkAttempts(attempts);
    }

    /** {@return the paper's protocol: 1000 learning cycles, 200 goals, open loop} */
    public static Protocol paper() {
        return new Protocol(PAPER_LEARNING_CYCLES, PAPER_EXPLOITATION_CYCLES, 1);
    }

    /** {@return a builder starting from {@link #paper()}} */
    public static Builder builder() {
        return new Builder();
    }

    /** {@return whether each goal is attempted once, without correction} */
    public boolean openLoop() {
        return attempts == 1;
    }

    private static void checkLearningCycles(int cycles) {
        if (cycles < 1) {
            throw new IllegalArgumentException("learningCycles must be >= 1, got " + cycles);
        }
    }

    private static void checkExploitationCycles(int cycles) {
        if (cycles < 1) {
            throw new IllegalArgumentException("exploitationCycles must be >= 1, got " + cycles);
        }
    }

    private static void checkAttempts(int attempts) {
        if (attempts < 1) {
            throw new IllegalArgumentException("attempts must be >= 1 (1: open loop), got " + attempts);
        }
    }

    /** Builds a {@link Protocol}; each setter checks its argument at once. */
    public static final class Builder {
        private int learningCycles = PAPER_LEARNING_CYCLES;
        private int exploitationCycles = PAPER_EXPLOITATION_CYCLES;
        private int attempts = 1;

        private Builder() {
        }

        /**
         * {@return this builder}
         *
         * @param cycles the number of exogenous learning situations, at least 1
         * @throws IllegalArgumentException if {@code cycles < 1}
         */
        public Builder learningCycles(int cycles) {
            checkLearningCycles(cycles);
            learningCycles = cycles;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param cycles the number of goals, at least 1
         * @throws IllegalArgumentException if {@code cycles < 1}
         */
        public Builder exploitationCycles(int cycles) {
            checkExploitationCycles(cycles);
            exploitationCycles = cycles;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param count the number of attempts per goal, at least 1 (1: open loop)
         * @throws IllegalArgumentException if {@code count < 1}
         */
        public Builder attempts(int count) {
            checkAttempts(count);
            attempts = count;
            return this;
        }

        /** {@return the protocol} */
        public Protocol build() {
            return new Protocol(learningCycles, exploitationCycles, attempts);
        }
    }
}
