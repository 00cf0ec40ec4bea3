package io.github.cnl.bench.tables;

import io.github.cnl.core.SeededRandom;
import java.util.List;
import java.util.stream.IntStream;

/**
 * The benchmark tables, each generated from a seed: training rows (with noise where the table has
 * some) and 1000 held-out rows with the noiseless truth.
 *
 * <ul>
 *   <li>{@code smooth}: 2 inputs uniform on [0, 1]², 2 outputs, sin(4x) + cos(3y) and a Gaussian bump
 *       exp(−((x − 0.5)² + (y − 0.3)²) / 0.1); 2000 rows.</li>
 *   <li>{@code friedman1}: Friedman's benchmark #1, 10 inputs uniform on [0, 1] of which 5 matter,
 *       10 sin(π x1 x2) + 20 (x3 − 0.5)² + 10 x4 + 5 x5 + N(0, 1); 2000 rows.</li>
 *   <li>{@code robot7}: the hand position (x, y, z, metres) of a 7-joint serial arm with the KUKA iiwa
 *       14's Denavit–Hartenberg parameters (d = 0.36, 0, 0.42, 0, 0.4, 0, 0.126; α = −π/2, π/2, π/2,
 *       −π/2, −π/2, π/2, 0; a = 0), joint angles uniform within ±170°, ±120°, ±170°, ±120°, ±170°,
 *       ±120°, ±175°; 3000 postures.</li>
 *   <li>{@code mixed6} (own): 6 inputs on ranges of different units ([0, 1], [0, 1000], [−0.001,
 *       0.001], [0, 1], [0, 1], [5, 6]), one output sin(2π x1) + (x2 / 1000)·(1000 x3) + |x4 − 0.5| + 0.5 x5
 *       (x6 does not matter) + N(0, 0.05); 2500 rows.</li>
 *   <li>{@code peaks3} (own): 3 inputs uniform on [−1, 1]³, 3 outputs of different scales:
 *       tanh(3 (x1 + x2)), 100 x3² − 50 x1 x2, 0.01 sin(2 x1 + x3); 1500 rows.</li>
 * </ul>
 */
public final class BenchTables {

    /** Held-out rows per table. */
    public static final int TEST_ROWS = 1000;

    private BenchTables() {
    }

    /** @return the names of every table, in order */
    public static List<String> names() {
        return List.of("smooth", "friedman1", "robot7", "mixed6", "peaks3");
    }

    /**
     * @param name a table's name ({@link #names()})
     * @param seed the seed of its rows
     * @return the table
     */
    public static BenchTable of(String name, long seed) {
        return of(name, seed, -1);
    }

    /**
     * @param name a table's name ({@link #names()})
     * @param seed the seed of its rows
     * @param rows the number of training rows, or −1 for the table's own
     * @return the table
     */
    public static BenchTable of(String name, long seed, int rows) {
        return switch (name) {
            case "smooth" -> make(name, seed, rows < 0 ? 2000 : rows, names("x", 2), List.of("f", "bump"),
                    BenchTables::smooth, 0);
            case "friedman1" -> make(name, seed, rows < 0 ? 2000 : rows, names("x", 10), List.of("y"),
                    BenchTables::friedman, 1);
            case "robot7" -> make(name, seed, rows < 0 ? 3000 : rows, names("q", 7), List.of("x", "y", "z"),
                    BenchTables::robot, 0);
            case "mixed6" -> make(name, seed, rows < 0 ? 2500 : rows, names("x", 6), List.of("y"),
                    BenchTables::mixed, 0.05);
            case "peaks3" -> make(name, seed, rows < 0 ? 1500 : rows, names("x", 3), List.of("a", "b", "c"),
                    BenchTables::peaks, 0);
            default -> throw new IllegalArgumentException("no table " + name + "; tables: " + names());
        };
    }

    private static List<String> names(String prefix, int count) {
        return IntStream.rangeClosed(1, count).mapToObj(i -> prefix + i).toList();
    }

    /** Draws inputs into the first n cells and writes the noiseless outputs after them. */
    private interface Function {
        void sample(SeededRandom random, double[] row);
    }

    private static BenchTable make(String name, long seed, int rows, List<String> inputs, List<String> outputs,
            Function f, double noise) {
        int n = inputs.size();
        int m = outputs.size();
        SeededRandom trainRandom = new SeededRandom(SeededRandom.derive(seed, 1));
        SeededRandom noiseRandom = new SeededRandom(SeededRandom.derive(seed, 2));
        SeededRandom testRandom = new SeededRandom(SeededRandom.derive(seed, 3));
        double[][] train = new double[rows][];
        for (int r = 0; r < rows; r++) {
            double[] row = new double[n + m];
            f.sample(trainRandom, row);
            for (int k = 0; k < m; k++) {
                row[n + k] += noise * noiseRandom.nextGaussian();
            }
            train[r] = row;
        }
        double[][] test = new double[TEST_ROWS][];
        for (int r = 0; r < TEST_ROWS; r++) {
            double[] row = new double[n + m];
            f.sample(testRandom, row);
            test[r] = row;
        }
        return new BenchTable(name, inputs, outputs, train, test);
    }

    private static void smooth(SeededRandom random, double[] row) {
        double x = random.nextDouble();
        double y = random.nextDouble();
        row[0] = x;
        row[1] = y;
        row[2] = Math.sin(4 * x) + Math.cos(3 * y);
        row[3] = Math.exp(-((x - 0.5) * (x - 0.5) + (y - 0.3) * (y - 0.3)) / 0.1);
    }

    private static void friedman(SeededRandom random, double[] row) {
        for (int i = 0; i < 10; i++) {
            row[i] = random.nextDouble();
        }
        row[10] = 10 * Math.sin(Math.PI * row[0] * row[1]) + 20 * (row[2] - 0.5) * (row[2] - 0.5) + 10 * row[3]
                + 5 * row[4];
    }

    private static final double[] D = {0.36, 0, 0.42, 0, 0.4, 0, 0.126};
    private static final double[] ALPHA = {-Math.PI / 2, Math.PI / 2, Math.PI / 2, -Math.PI / 2, -Math.PI / 2,
        Math.PI / 2, 0};
    private static final double[] LIMIT_DEGREES = {170, 120, 170, 120, 170, 120, 175};

    private static void robot(SeededRandom random, double[] row) {
        for (int j = 0; j < 7; j++) {
            double limit = Math.toRadians(LIMIT_DEGREES[j]);
            row[j] = -limit + 2 * limit * random.nextDouble();
        }
        double[] position = position(row);
        System.arraycopy(position, 0, row, 7, 3);
    }

    /**
     * @param q at least 7 joint angles, radians
     * @return the hand position of the iiwa-like chain (standard DH, a = 0)
     */
    static double[] position(double[] q) {
        double[][] t = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
        for (int j = 0; j < 7; j++) {
            double ct = Math.cos(q[j]);
            double st = Math.sin(q[j]);
            double ca = Math.cos(ALPHA[j]);
            double sa = Math.sin(ALPHA[j]);
            double[][] a = {{ct, -st * ca, st * sa, 0}, {st, ct * ca, -ct * sa, 0}, {0, sa, ca, D[j]}, {0, 0, 0, 1}};
            double[][] p = new double[4][4];
            for (int r = 0; r < 4; r++) {
                for (int c = 0; c < 4; c++) {
                    double s = 0;
                    for (int k = 0; k < 4; k++) {
                        s += t[r][k] * a[k][c];
                    }
                    p[r][c] = s;
                }
            }
            t = p;
        }
        return new double[] {t[0][3], t[1][3], t[2][3]};
    }

    private static void mixed(SeededRandom random, double[] row) {
        row[0] = random.nextDouble();
        row[1] = 1000 * random.nextDouble();
        row[2] = -0.001 + 0.002 * random.nextDouble();
        row[3] = random.nextDouble();
        row[4] = random.nextDouble();
        row[5] = 5 + random.nextDouble();
        row[6] = Math.sin(2 * Math.PI * row[0]) + (row[1] / 1000) * (1000 * row[2]) + Math.abs(row[3] - 0.5)
                + 0.5 * row[4];
    }

    private static void peaks(SeededRandom random, double[] row) {
        for (int i = 0; i < 3; i++) {
            row[i] = -1 + 2 * random.nextDouble();
        }
        row[3] = Math.tanh(3 * (row[0] + row[1]));
        row[4] = 100 * row[2] * row[2] - 50 * row[0] * row[1];
        row[5] = 0.01 * Math.sin(2 * row[0] + row[2]);
    }
}
