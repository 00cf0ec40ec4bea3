package io.github.cnl.core.model;

import io.github.cnl.core.SeededRandom;
import java.lang.management.ManagementFactory;
import java.util.Arrays;
import java.util.Locale;
import org.apache.commons.math3.stat.regression.MillerUpdatingRegression;

/**
 * A plain benchmark harness (not a test) of the local model update: the lean
 * {@link WeightedMillerRegression} against Commons Math's {@code MillerUpdatingRegression} on the
 * same rows, then whole updates, {@link ReferenceUpdate} (Commons Math) against {@link AffineModelUpdate} in
 * both {@link UpdateWeighting} forms, on the learner's typical updates: {@code m} situations at weight
 * 0.1 for n = 3 perceptions (10 to 450 rows in the paper's form) and for n = 31 (37 rows).
 *
 * <p>Run with {@code mvn -o -q test-compile exec:java -Dexec.mainClass=io.github.cnl.core.model.RegressionBenchmark
 * -Dexec.classpathScope=test}; options as system properties: {@code -Dbench.seconds=0.5} (per measure),
 * {@code -Dbench.rounds=5}, {@code -Dbench.clock=cpu|wall}. One thread; each measure is the median of
 * its rounds, the rounds of the implementations alternate, and a warm-up round of each comes first.
 * Time is the thread's CPU time by default (on a shared machine the wall clock also measures the
 * neighbours), allocation the thread's allocated bytes ({@code com.sun.management.ThreadMXBean}), both
 * per update.
 */
public final class RegressionBenchmark {

    private static final double WEIGHT = 0.1;
    private static final int POOL = 64;
    private static final int[][] CASES = {{3, 1}, {3, 5}, {3, 15}, {3, 45}, {31, 1}};

    private RegressionBenchmark() {
    }

    /**
     * @param args unused; see the class comment for the properties
     */
    public static void main(String[] args) {
        double seconds = Double.parseDouble(System.getProperty("bench.seconds", "0.5"));
        int rounds = Integer.parseInt(System.getProperty("bench.rounds", "5"));
        System.out.println("Same rows, one fit each: Commons Math (addObservations + regress) against the lean engine");
        System.out.println(" n   m  rows | commons rows/us  B/update | lean rows/us  B/update | speed-up");
        for (int[] c : CASES) {
            engines(c[0], c[1], seconds, rounds);
        }
        System.out.println();
        System.out.println("Whole updates at w = 0.1 (us per update, bytes per update)");
        System.out.println(" n   m | MillerLocalModel        | lean, artificial (rows)  | lean, row weights (rows)");
        for (int[] c : CASES) {
            updates(c[0], c[1], seconds, rounds);
        }
    }

    /** The rows of one paper-form update: artificial situations around a box centre, then the situations. */
    private record Rows(double[][] x, double[] y) {
        static Rows of(int n, int m, SeededRandom random) {
            int artificial = MillerLocalModel.artificialCount(m, WEIGHT, n);
            int repetitions = MillerLocalModel.repetitions(artificial, m, WEIGHT);
            double[][] x = new double[artificial + m * repetitions][];
            double[] y = new double[x.length];
            double[] a = new double[n + 1];
            for (int i = 0; i <= n; i++) {
                a[i] = random.nextGaussian();
            }
            MillerLocalModel model = new MillerLocalModel(a);
            int row = 0;
            for (int k = 0; k < artificial; k++) {
                double[] p = point(n, random);
                x[row] = p;
                y[row++] = model.predict(p);
            }
            for (int s = 0; s < m; s++) {
                double[] p = point(n, random);
                double label = random.nextGaussian();
                for (int r = 0; r < repetitions; r++) {
                    x[row] = p;
                    y[row++] = label;
                }
            }
            return new Rows(x, y);
        }

        static double[] point(int n, SeededRandom random) {
            double[] p = new double[n];
            for (int i = 0; i < n; i++) {
                p[i] = 10 + 0.2 * random.nextGaussian();
            }
            return p;
        }
    }

    /** One timed loop: {@code run(k)} does update number k and returns something to keep. */
    private interface Work {
        double run(int k);
    }

    /** The clock of the measures: the thread's CPU time, or the wall clock. */
    private static long now(com.sun.management.ThreadMXBean threads, boolean cpu) {
        return cpu ? threads.getCurrentThreadCpuTime() : System.nanoTime();
    }

    /** Median seconds per call and bytes per call of each work, alternating their rounds. */
    private static double[][] measure(double seconds, int rounds, Work... works) {
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        boolean cpu = !"wall".equals(System.getProperty("bench.clock", "cpu"));
        long id = Thread.currentThread().getId();
        int[] calls = new int[works.length];
        double sink = 0;
        for (int w = 0; w < works.length; w++) {
            // Warm-up, and the number of calls that fills the time of one round.
            long t0 = now(threads, cpu);
            int k = 0;
            while (now(threads, cpu) - t0 < seconds * 1e9) {
                sink += works[w].run(k++);
            }
            calls[w] = Math.max(1, k);
        }
        double[][] times = new double[works.length][rounds];
        double[] bytes = new double[works.length];
        for (int r = 0; r < rounds; r++) {
            for (int w = 0; w < works.length; w++) {
                long b0 = threads.getThreadAllocatedBytes(id);
                long t0 = now(threads, cpu);
                for (int k = 0; k < calls[w]; k++) {
                    sink += works[w].run(k);
                }
                long t1 = now(threads, cpu);
                long b1 = threads.getThreadAllocatedBytes(id);
                times[w][r] = (t1 - t0) / 1e9 / calls[w];
                bytes[w] = (double) (b1 - b0) / calls[w];
            }
        }
        if (sink == 42.4242) {
            System.out.println();
        }
        double[][] result = new double[works.length][];
        for (int w = 0; w < works.length; w++) {
            Arrays.sort(times[w]);
            result[w] = new double[] {times[w][rounds / 2], bytes[w]};
        }
        return result;
    }

    private static void engines(int n, int m, double seconds, int rounds) {
        SeededRandom random = new SeededRandom(SeededRandom.derive(11, n, m));
        Rows[] pool = new Rows[POOL];
        for (int k = 0; k < POOL; k++) {
            pool[k] = Rows.of(n, m, random);
        }
        WeightedMillerRegression lean = new WeightedMillerRegression(n);
        double[] out = new double[n + 1];
        Work commons = k -> {
            Rows rows = pool[k % POOL];
            MillerUpdatingRegression regression = new MillerUpdatingRegression(n, true);
            regression.addObservations(rows.x(), rows.y());
            return regression.regress().getParameterEstimates()[0];
        };
        Work leanFit = k -> {
            Rows rows = pool[k % POOL];
            lean.clear();
            for (int j = 0; j < rows.x().length; j++) {
                lean.addRow(rows.x()[j], 0, rows.y()[j]);
            }
            lean.fit(out);
            return out[0];
        };
        double[][] r = measure(seconds, rounds, commons, leanFit);
        int rows = pool[0].x().length;
        System.out.printf(Locale.ROOT, "%2d %3d %5d | %15.2f %9.0f | %12.2f %9.0f | %7.2fx%n", n, m, rows,
                rows / (r[0][0] * 1e6), r[0][1], rows / (r[1][0] * 1e6), r[1][1], r[0][0] / r[1][0]);
    }

    /** The arguments of one update: a box, situations in it and a starting model. */
    private record Situations(double[][] xs, double[] ys, double[] start, double[] end, double[] model) {
        static Situations of(int n, int m, SeededRandom random) {
            double[] start = new double[n];
            double[] end = new double[n];
            double[] model = new double[n + 1];
            for (int i = 0; i < n; i++) {
                start[i] = random.nextDouble(-50, 50);
                end[i] = start[i] + random.nextDouble(0.5, 3);
                model[i + 1] = random.nextGaussian();
            }
            model[0] = random.nextGaussian();
            double[][] xs = new double[m][n];
            double[] ys = new double[m];
            for (int s = 0; s < m; s++) {
                for (int i = 0; i < n; i++) {
                    xs[s][i] = random.nextDouble(start[i], end[i]);
                }
                ys[s] = new MillerLocalModel(model).predict(xs[s]) + random.nextGaussian();
            }
            return new Situations(xs, ys, start, end, model);
        }
    }

    private static void updates(int n, int m, double seconds, int rounds) {
        SeededRandom random = new SeededRandom(SeededRandom.derive(12, n, m));
        Situations[] pool = new Situations[POOL];
        MillerLocalModel[] today = new MillerLocalModel[POOL];
        double[][] artificialModels = new double[POOL][];
        double[][] weightedModels = new double[POOL][];
        for (int k = 0; k < POOL; k++) {
            pool[k] = Situations.of(n, m, random);
            today[k] = new MillerLocalModel(pool[k].model());
            artificialModels[k] = pool[k].model().clone();
            weightedModels[k] = pool[k].model().clone();
        }
        SeededRandom r1 = new SeededRandom(1);
        SeededRandom r2 = new SeededRandom(1);
        SeededRandom r3 = new SeededRandom(1);
        AffineModelUpdate artificial = new AffineModelUpdate(n, UpdateWeighting.ARTIFICIAL_SITUATIONS);
        AffineModelUpdate weighted = new AffineModelUpdate(n, UpdateWeighting.ROW_WEIGHTS);
        Work commons = k -> {
            Situations s = pool[k % POOL];
            ReferenceUpdate.update(today[k % POOL], s.xs(), s.ys(), m, WEIGHT, s.start(), s.end(), r1);
            return today[k % POOL].coefficient(0);
        };
        Work leanArtificial = k -> {
            Situations s = pool[k % POOL];
            artificial.update(artificialModels[k % POOL], s.xs(), s.ys(), m, WEIGHT, s.start(), s.end(), r2);
            return artificialModels[k % POOL][0];
        };
        Work leanWeighted = k -> {
            Situations s = pool[k % POOL];
            weighted.update(weightedModels[k % POOL], s.xs(), s.ys(), m, WEIGHT, s.start(), s.end(), r3);
            return weightedModels[k % POOL][0];
        };
        double[][] r = measure(seconds, rounds, commons, leanArtificial, leanWeighted);
        System.out.printf(Locale.ROOT, "%2d %3d | %8.2f us %8.0f B | %7.2f us %6.0f B (%3d) | %7.2f us %6.0f B (%3d)%n",
                n, m, r[0][0] * 1e6, r[0][1], r[1][0] * 1e6, r[1][1], artificial.rows(m, WEIGHT),
                r[2][0] * 1e6, r[2][1], weighted.rows(m, WEIGHT));
    }
}
