package io.github.cnl.example;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.SeededRandom;
import java.util.Locale;

/**
 * Learns f(x, y) = sin(x) + 0.5 y on [0, 3]<sup>2</sup> from 3000 random situations with cnl as a
 * plain library dependency, then measures the mean absolute error on 500 other points.
 *
 * <p>Exits with status 1 if that error is above {@link #MAX_MEAN_ERROR}, the learner's error margin ε:
 * a context keeps its place only while its predictions are within ε of the oracle (a worse one
 * shrinks away from the situation), so on the points the contexts cover the error is at most ε, and
 * the few points between contexts are answered by the nearest one, whose local affine model is still
 * close on a function this smooth. A mean above ε therefore means the library did not learn.
 */
public final class LearnAFunction {

    /** The learner's error margin ε, in units of f (whose range on the domain is about 2.5). */
    static final double ERROR_MARGIN = 0.05;
    /** The bound on the mean absolute error: the error margin. */
    static final double MAX_MEAN_ERROR = ERROR_MARGIN;

    private static final int TRAINING = 3000;
    private static final int HELD_OUT = 500;

    private LearnAFunction() {
    }

    static double f(double x, double y) {
        return Math.sin(x) + 0.5 * y;
    }

    /**
     * @param args none
     */
    public static void main(String[] args) {
        double meanError = learnAndMeasure();
        if (!(meanError <= MAX_MEAN_ERROR)) {
            System.err.printf(Locale.ROOT, "mean error %.5f is above the bound %.3f%n", meanError, MAX_MEAN_ERROR);
            System.exit(1);
        }
    }

    /**
     * Learns f, prints what was learnt and the error on the held-out points.
     *
     * @return the mean absolute error on the held-out points
     */
    static double learnAndMeasure() {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder()
                .perceptions(2)
                .errorMargin(ERROR_MARGIN)
                .seed(2024)
                .build());
        SeededRandom data = new SeededRandom(SeededRandom.derive(7, 0));
        for (int k = 0; k < TRAINING; k++) {
            double x = 3 * data.nextDouble();
            double y = 3 * data.nextDouble();
            learner.learn(new double[] {x, y}, f(x, y));
        }
        SeededRandom test = new SeededRandom(SeededRandom.derive(7, 1));
        double sum = 0;
        for (int k = 0; k < HELD_OUT; k++) {
            double x = 3 * test.nextDouble();
            double y = 3 * test.nextDouble();
            sum += Math.abs(learner.predict(new double[] {x, y}) - f(x, y));
        }
        double meanError = sum / HELD_OUT;
        LearnerStatistics s = learner.statistics();
        System.out.printf(Locale.ROOT, "f(x, y) = sin(x) + 0.5 y on [0, 3]^2: %d situations learnt, %d contexts%n",
                s.learningCycles(), s.contextsAlive());
        System.out.printf(Locale.ROOT, "mean absolute error on %d held-out points: %.5f (bound %.3f)%n",
                HELD_OUT, meanError, MAX_MEAN_ERROR);
        return meanError;
    }
}
