package io.github.cnl.bench;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import java.util.Locale;

/**
 * A plain study harness (not a test) of what units and outliers do to the learner, and what fixed
 * perception ranges change: f(x, y) = sin(4x) + cos(3y) on [0, 1]², learnt from uniform random
 * points, one input rescaled by a factor s (the learner sees s·x), or one outlier at x = 1000 among
 * the training points; the score is the mean absolute error over uniform test points inside [0, 1]²,
 * per seed, with and without {@code perceptionRanges} matching the true ones.
 *
 * <p>Run with {@code mvn -o -q test-compile exec:java -Dexec.mainClass=io.github.cnl.bench.UnitsStudy
 * -Dexec.classpathScope=test}; properties {@code -Dunits.seeds=1001,1002 -Dunits.kn=0,4 -Dunits.train=2000}.
 */
public final class UnitsStudy {

    private UnitsStudy() {
    }

    /** One learning run of the study. */
    public record Setup(double scale, boolean outlier, boolean fixedRanges, double kN, int train, long seed) {
    }

    /**
     * @param x the first input, in its natural units
     * @param y the second input
     * @return the function learnt
     */
    public static double f(double x, double y) {
        return Math.sin(4 * x) + Math.cos(3 * y);
    }

    /**
     * @param s the run
     * @return the mean absolute error over 1000 uniform test points of [0, 1]²
     */
    public static double error(Setup s) {
        LearnerConfig.Builder b = LearnerConfig.builder().perceptions(2).errorMargin(0.02).precisionRange(0.03)
                .neighborhoodMultiplier(s.kN()).seed(s.seed());
        if (s.fixedRanges()) {
            b.perceptionRanges(new double[] {0, 0}, new double[] {s.scale(), 1});
        }
        ContextLearner learner = new ContextLearner(b.build());
        SeededRandom data = new SeededRandom(s.seed() * 31 + 7);
        for (int k = 0; k < s.train(); k++) {
            double x = data.nextDouble();
            double y = data.nextDouble();
            if (s.outlier() && k == s.train() / 10) {
                learner.learn(new double[] {1000 * s.scale(), y}, f(1000, y));
                continue;
            }
            learner.learn(new double[] {s.scale() * x, y}, f(x, y));
        }
        SeededRandom test = new SeededRandom(s.seed() * 17 + 3);
        double sum = 0;
        int count = 1000;
        for (int k = 0; k < count; k++) {
            double x = test.nextDouble();
            double y = test.nextDouble();
            sum += Math.abs(learner.predict(new double[] {s.scale() * x, y}) - f(x, y));
        }
        return sum / count;
    }

    /**
     * @param args unused; see the class comment for the properties
     */
    public static void main(String[] args) {
        long[] seeds = java.util.Arrays.stream(System.getProperty("units.seeds", "1001,1002,1003").split(","))
                .mapToLong(Long::parseLong).toArray();
        double[] kns = java.util.Arrays.stream(System.getProperty("units.kn", "0,4").split(","))
                .mapToDouble(Double::parseDouble).toArray();
        int train = Integer.parseInt(System.getProperty("units.train", "2000"));
        double[] scales = {1, 1e-9, 1e-3, 1e-1, 10, 1e3, 1e9};
        System.out.println("k_N  scale   outlier  ranges    MAE per seed ... mean");
        for (double kN : kns) {
            for (boolean fixed : new boolean[] {false, true}) {
                for (double scale : scales) {
                    row(kN, scale, false, fixed, train, seeds);
                }
                row(kN, 1, true, fixed, train, seeds);
            }
        }
    }

    private static void row(double kN, double scale, boolean outlier, boolean fixed, int train, long[] seeds) {
        StringBuilder line = new StringBuilder(String.format(Locale.ROOT, "%-4s %-7s %-8s %-9s", kN, scale,
                outlier ? "x=1000" : "-", fixed ? "fixed" : "observed"));
        double mean = 0;
        for (long seed : seeds) {
            double e = error(new Setup(scale, outlier, fixed, kN, train, seed));
            mean += e / seeds.length;
            line.append(String.format(Locale.ROOT, " %.5f", e));
        }
        line.append(String.format(Locale.ROOT, "  mean %.5f", mean));
        System.out.println(line);
    }
}
