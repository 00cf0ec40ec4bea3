package io.github.cnl.figures;

/**
 * Where the points of a figure against the executions per goal go ({@code attempts.png},
 * {@code solved.png}): a closed loop's point at its k &ge; 1, shifted a little sideways by its group
 * (an arm, a learning-situation count) so that error bars do not hide each other; the methods that
 * do not execute as markers near 0, each method a block of one slot per group, one empty slot
 * between blocks, the whole clear of the points at k = 1. Also the x range that shows them all.
 *
 * @param groups the groups (arms or learning-situation counts), at least 1
 * @param methodsAtZero the methods drawn at 0, in their order
 */
record ExecutionsAxis(int groups, int methodsAtZero) {

    /** The sideways shift between the points of two groups at k &ge; 1. */
    private static final double DODGE = 0.06;
    /** The sideways shift between two neighbouring markers at 0: wider, to keep them apart. */
    private static final double ZERO_DODGE = 0.12;
    /** The spread of the markers at 0 (every method's block, one slot apart) before it grows leftwards. */
    private static final double ZERO_WIDTH = 1.1;
    /** The narrowest shift between two neighbouring markers at 0: below it, the markers' spread grows. */
    private static final double ZERO_MIN_DODGE = 0.07;
    /** The rightmost place of a marker at 0, clear of the points at k = 1. */
    private static final double ZERO_RIGHT = 0.55;
    /** The widest spread of the points at one k &ge; 1. */
    private static final double WIDTH_AT_K = 0.5;
    private static final double X_MARGIN = 0.5;
    private static final double ZERO_MARGIN = 0.75;

    private int slots() {
        return Math.max(1, methodsAtZero * (groups + 1) - 1);
    }

    private double zeroStep() {
        return Math.min(ZERO_DODGE, Math.max(ZERO_MIN_DODGE, ZERO_WIDTH / Math.max(1, slots() - 1)));
    }

    /** {@return the place of the tick at 0: the centre of the markers there} */
    double zeroCentre() {
        return Math.min(0, ZERO_RIGHT - zeroStep() * (slots() - 1) / 2);
    }

    /**
     * {@return the x of a marker at 0}
     *
     * @param method the method's index among those at 0
     * @param group the group's index
     */
    double atZero(int method, int group) {
        return zeroCentre() + zeroStep() * (method * (groups + 1) + group - (slots() - 1) / 2.0);
    }

    /**
     * {@return the x of a closed loop's point}
     *
     * @param k its executions per goal, &ge; 1
     * @param group the group's index
     */
    double atK(int k, int group) {
        double place = group - (groups - 1) / 2.0;
        return k + place * Math.min(DODGE, WIDTH_AT_K / Math.max(1, groups - 1));
    }

    /**
     * {@return the lower end of the x axis}
     *
     * @param firstTick the first tick (the zero centre, or the smallest k)
     * @param lowestX the smallest x of a point
     */
    static double lower(double firstTick, double lowestX) {
        return Math.min(firstTick - (firstTick < 1 ? ZERO_MARGIN : X_MARGIN), lowestX - X_MARGIN / 2);
    }

    /**
     * {@return the upper end of the x axis}
     *
     * @param lastTick the last tick, the largest k
     */
    static double upper(double lastTick) {
        return lastTick + X_MARGIN;
    }
}
