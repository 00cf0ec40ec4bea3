package io.github.cnl.reach;

import io.github.cnl.core.model.Cholesky;
import java.util.Arrays;
import java.util.Objects;
import java.util.Optional;

/**
 * A provider that fits the structure of a serial chain of revolute joints to the stored situations
 * nearest to a posture θ<sub>a</sub> (joint space, wrapped differences, {@link FitSettings}' count
 * and Gaussian weights). Around any posture such a chain's tip is exactly
 * x(θ<sub>a</sub> + δ) = T<sub>1</sub>(δ<sub>1</sub>) ··· T<sub>n</sub>(δ<sub>n</sub>) x<sub>a</sub>,
 * T<sub>j</sub>(δ) the rotation by δ about joint j's axis, the line (ω<sub>j</sub>, p<sub>j</sub>)
 * it has at θ<sub>a</sub> (the product of exponentials with θ<sub>a</sub> as reference): 6n + 3
 * unknowns (the lines, x<sub>a</sub>) that hold over radians, where a local affine fit over
 * neighbours radians apart is a chord. They are fitted by Levenberg-Marquardt on the weighted
 * squared misses, started from the affine fit's slopes c<sub>j</sub> (each axis perpendicular to
 * its c<sub>j</sub> at one of a few fixed angles, its point where ω<sub>j</sub> × (x<sub>a</sub> −
 * p<sub>j</sub>) = c<sub>j</sub>, x<sub>a</sub> at the nearest situation's position); the
 * Jacobian is then column j = ω<sub>j</sub> × (x<sub>a</sub> − p<sub>j</sub>). Everything comes
 * from the samples: the chain's kinematics are never read.
 *
 * <p>Its support is the affine fit's (the distance to the farthest neighbour) times the fit's
 * relative miss (the weighted RMS miss over the weighted RMS displacement of the neighbours from
 * x<sub>a</sub>), at least {@value #MIN_SUPPORT} rad: the step's shrink then follows how well the
 * structure explains the data. Where the structure does not explain them (a relative miss above
 * {@value #MAX_MISS}: joints that slide, a task that is not a chain's tip), the affine fit is
 * answered instead.
 *
 * <p>Such a structure holds over the whole joint space, not only around θ<sub>a</sub>. So the
 * structure is first fitted once, around one of the first stored situations and over the first m
 * of them (m the largest power of two not above their count, at least twice the neighbours of a
 * fit): the local fit around that situation, fitted again to the first {@value #POLISHED} of the m
 * with equal weights unless it already explains all m within {@value #EXACT_MISS} (exact data).
 * Where it explains all m within a relative miss of {@value #WHOLE_MISS} (the RMS miss over
 * the RMS spread of their positions), every Jacobian is that structure's at the posture asked,
 * carried there by its own rotations, with support 0: a model of the whole chain, asked again
 * wherever it is needed, as an exact Jacobian is. It is fitted again when the count reaches the
 * next power of two, and is a function of the stored situations alone (the same once a reacher is
 * saved and read again). Where no chain of revolute joints explains them exactly, joints are taken
 * to slide (prismatic: a translation along the axis) one more at a time ({@link #fitWhole}), up to
 * {@value #MAX_SLIDING} of them in a chain of at most {@value #MAX_SLIDING_CHAIN} joints. The
 * local fit answers where no structure explains them. Deterministic; not thread-safe; its scratch
 * is allocated once.
 */
final class ChainJacobian implements JacobianProvider {

    /** The relative miss above which the affine fit is answered instead. */
    static final double MAX_MISS = 0.2;
    /** The smallest support answered, rad (0 would mean an exact Jacobian). */
    static final double MIN_SUPPORT = 1e-9;
    /** The relative miss at which no further start is tried. */
    private static final double GOOD_MISS = 1e-4;
    private static final int STARTS = 4;
    /** The relative miss over every situation it was fitted on below which the whole chain's structure is answered. */
    static final double WHOLE_MISS = 1e-2;
    /** The relative miss over every situation below which the structure fitted around one of them is not fitted to them again. */
    static final double EXACT_MISS = 1e-6;
    /** The situations the whole chain's structure is fitted around, in turn, until one explains them all. */
    static final int ANCHORS = 4;
    /** The most joints taken to slide. */
    static final int MAX_SLIDING = 3;
    /** The most joints of a chain whose joints are tried as sliding ones (each round fits the structure n times). */
    static final int MAX_SLIDING_CHAIN = 12;
    /** How many of the first situations the whole chain's structure is fitted to again, with equal weights. */
    static final int POLISHED = 1024;
    private static final int ITERATIONS = 60;

    private final SampleStore samples;
    private final FitSettings settings;
    private final SampleJacobian affine;
    private final NearestSelection selection;
    private final int n;
    private final int unknowns;
    private final int capacity;
    private final double[][] deltas;
    private final double[][] targets;
    private final double[] weights;
    private final double[] params;
    private final double[] trial;
    private final double[] best;
    private final double[][] normal;
    private final double[][] rhs;
    private final double[][] matrix;
    private final double[] gradientRow;
    private final double[][] rotations;
    private final double[][] prefix;
    private final double[][] points;
    private final double[] block;
    private final double[] local = new double[18];
    private final double[] turn = new double[9];
    private final double[] axisTurn = new double[9];
    private final double[] tip = new double[3];
    private final boolean wholeChain;
    /** Which joints the structure takes to slide: none but in the trials of {@link #fitWhole}. */
    private final boolean[] sliding;
    private int wholeCount = -1;
    private ChainLines whole;

    /**
     * @param samples the stored situations (read at each call, so later additions count)
     * @param settings how many neighbours, their weights and the ridge of the affine fit
     */
    ChainJacobian(SampleStore samples, FitSettings settings) {
        this(samples, settings, true, settings.neighbors());
    }

    /**
     * @param samples the stored situations (read at each call, so later additions count)
     * @param settings how many neighbours, their weights and the ridge of the affine fit
     * @param wholeChain whether the structure of the whole chain is tried first ({@link #wholeChain()}),
     *     or only the local fit answers
     * @param capacity how many situations a fit may take, at least the neighbours
     */
    private ChainJacobian(SampleStore samples, FitSettings settings, boolean wholeChain, int capacity) {
        this.wholeChain = wholeChain;
        this.samples = Objects.requireNonNull(samples, "samples");
        this.settings = Objects.requireNonNull(settings, "settings");
        if (samples.taskDimension() != 3) {
            throw new IllegalArgumentException("a chain's structure is fitted in 3 task coordinates, got "
                    + samples.taskDimension());
        }
        this.n = samples.joints();
        this.sliding = new boolean[n];
        this.affine = new SampleJacobian(samples, settings);
        this.selection = new NearestSelection(settings.neighbors());
        this.capacity = capacity;
        this.unknowns = 6 * n + 3;
        this.deltas = new double[capacity][n];
        this.targets = new double[capacity][3];
        this.weights = new double[capacity];
        this.params = new double[unknowns];
        this.trial = new double[unknowns];
        this.best = new double[unknowns];
        this.normal = new double[unknowns][unknowns];
        this.rhs = new double[1][unknowns];
        this.matrix = new double[unknowns][unknowns];
        this.gradientRow = new double[unknowns];
        this.rotations = new double[n][9];
        this.prefix = new double[n + 1][9];
        this.points = new double[n + 1][3];
        this.block = new double[3 * unknowns];
    }

    @Override
    public int joints() {
        return n;
    }

    @Override
    public int taskDimension() {
        return 3;
    }

    /**
     * @throws IllegalStateException if fewer than 2 situations are stored
     */
    @Override
    public LocalJacobian at(double[] posture) {
        Vectors.check(posture, n, "posture");
        ChainLines whole = wholeChain();
        if (whole != null) {
            return new LocalJacobian(whole.jacobian(posture), 0);
        }
        LocalJacobian chord = affine.at(posture);
        double miss = fit(JointSpace.wrapped(posture), chord);
        if (!(miss <= MAX_MISS)) {
            return chord;
        }
        double[][] jacobian = new double[3][n];
        for (int j = 0; j < n; j++) {
            double[] w = ChainLines.unitAxis(best, j);
            double rx = best[6 * n] - best[6 * j + 3];
            double ry = best[6 * n + 1] - best[6 * j + 4];
            double rz = best[6 * n + 2] - best[6 * j + 5];
            jacobian[0][j] = w[1] * rz - w[2] * ry;
            jacobian[1][j] = w[2] * rx - w[0] * rz;
            jacobian[2][j] = w[0] * ry - w[1] * rx;
        }
        return new LocalJacobian(jacobian, Math.max(MIN_SUPPORT, chord.support() * miss));
    }

    /** {@return the whole chain's structure's tip at the posture, where it explains the stored situations ({@link #wholeChain()})} */
    @Override
    public Optional<double[]> position(double[] posture) {
        Vectors.check(posture, n, "posture");
        ChainLines lines = wholeChain();
        return lines == null ? Optional.empty() : Optional.of(lines.position(posture));
    }

    /**
     * {@return the structure fitted once over the first m stored situations, m the largest power
     *     of two not above their count, if it explains all m within {@value #WHOLE_MISS}; null if it
     *     does not, if m &lt; twice the neighbours of a fit, or for a provider that fits only locally}
     *     The fit is the local one at each of the first {@value #ANCHORS} situations' postures in turn,
     *     over those m alone, so that the structure is a function of the stored situations: the same
     *     after the store is saved and read again, and refitted only when the count reaches the next
     *     power of two.
     */
    private ChainLines wholeChain() {
        int m = Integer.highestOneBit(samples.size());
        if (!wholeChain || m < 2 * settings.neighbors()) {
            return null;
        }
        if (m != wholeCount) {
            wholeCount = m;
            whole = fitWhole(m);
        }
        return whole;
    }

    /**
     * {@return the structure of the whole chain over the first m stored situations, or null if none
     *     explains them: a chain of revolute joints first; unless that one is exact, the joints are
     *     then taken to slide one more at a time (at most {@value #MAX_SLIDING}, in a chain of at
     *     most {@value #MAX_SLIDING_CHAIN} joints), each time the one whose sliding best explains them
     *     around the first situation, for as long as that improves, and a structure with sliding
     *     joints replaces the one before if it misses by less than half as much}
     *
     * @param m how many of the first situations, a power of two &ge; twice the neighbours
     */
    private ChainLines fitWhole(int m) {
        SampleStore first = new SampleStore(n, 3);
        for (int i = 0; i < m; i++) {
            first.learn(samples.posture(i), samples.position(i));
        }
        int polished = Math.min(m, POLISHED);
        ChainJacobian local = new ChainJacobian(first, settings, false, Math.max(settings.neighbors(), polished));
        Fitted revolute = local.explaining(m, polished);
        ChainLines lines = revolute == null ? null : revolute.lines();
        double missed = revolute == null ? Double.POSITIVE_INFINITY : revolute.miss();
        double around = local.missAroundFirst(m);
        int rounds = n <= MAX_SLIDING_CHAIN ? Math.min(n, MAX_SLIDING) : 0;
        for (int round = 0; !(missed <= EXACT_MISS) && round < rounds; round++) {
            int slide = -1;
            for (int j = 0; j < n; j++) {
                if (!local.sliding[j]) {
                    local.sliding[j] = true;
                    double trial = local.missAroundFirst(m);
                    local.sliding[j] = false;
                    if (trial < around) {
                        around = trial;
                        slide = j;
                    }
                }
            }
            if (slide < 0) {
                break;
            }
            local.sliding[slide] = true;
            Fitted sliding = local.explaining(m, polished);
            if (sliding != null && sliding.miss() < missed / 2) {
                lines = sliding.lines();
                missed = sliding.miss();
            }
        }
        return lines;
    }

    /**
     * {@return the structure fitted around each of the first {@value #ANCHORS} situations in turn
     *     (fitted again to the first {@code polished} unless it is exact) that first explains all
     *     {@code m} within {@value #WHOLE_MISS}, with its relative miss over them, or null}
     *
     * @param m how many of the first situations it must explain
     * @param polished how many of them it is fitted again to
     */
    private Fitted explaining(int m, int polished) {
        for (int a = 0; a < ANCHORS; a++) {
            double[] anchor = JointSpace.wrapped(samples.posture(a));
            if (fit(anchor, affine.at(anchor)) <= MAX_MISS) {
                ChainLines lines = new ChainLines(n, best, anchor, sliding);
                double miss = lines.relativeMiss(samples, m);
                if (!(miss <= EXACT_MISS)) {
                    lines = polish(anchor, polished);
                    miss = lines.relativeMiss(samples, m);
                }
                if (miss <= WHOLE_MISS) {
                    return new Fitted(lines, miss);
                }
            }
        }
        return null;
    }

    /** A structure and its relative miss over the situations it explains. */
    private record Fitted(ChainLines lines, double miss) {
    }

    /** {@return the relative miss over the first m situations of the structure fitted around the first one, infinite if none} */
    private double missAroundFirst(int m) {
        double[] anchor = JointSpace.wrapped(samples.posture(0));
        double local = fit(anchor, affine.at(anchor));
        double miss = Double.isFinite(local) ? new ChainLines(n, best, anchor, sliding).relativeMiss(samples, m)
                : Double.POSITIVE_INFINITY;
        return Double.isNaN(miss) ? Double.POSITIVE_INFINITY : miss;
    }

    /**
     * {@return the structure of {@link #best}, fitted again by Levenberg-Marquardt to the first
     *     {@code count} stored situations with equal weights (all of them carry its information, and
     *     their noise averages out), from {@link #best} itself}
     *
     * @param reference the posture {@link #best} was fitted around, wrapped
     * @param count how many of the first situations, at most the capacity
     */
    private ChainLines polish(double[] reference, int count) {
        double[] postures = samples.wrappedPosturesView();
        double[] positions = samples.positionsView();
        for (int r = 0; r < count; r++) {
            for (int j = 0; j < n; j++) {
                deltas[r][j] = JointSpace.wrappedDifference(postures[r * n + j], reference[j]);
            }
            System.arraycopy(positions, r * 3, targets[r], 0, 3);
            weights[r] = 1;
        }
        System.arraycopy(best, 0, params, 0, unknowns);
        solve(count);
        return new ChainLines(n, params, reference, sliding);
    }

    /**
     * Fits the structure to the situations nearest to a posture, from the starts of its chord, into
     * {@link #best}.
     *
     * @param query the posture, wrapped
     * @param chord the affine fit there
     * @return the relative miss reached, infinite if the neighbours do not spread
     */
    private double fit(double[] query, LocalJacobian chord) {
        selection.reset(Math.min(settings.neighbors(), samples.size()));
        samples.nearestPostures(query, selection);
        int count = selection.size();
        double farthest = selection.distance(count - 1);
        double[] postures = samples.wrappedPosturesView();
        double[] positions = samples.positionsView();
        int nearest = selection.index(0);
        double spread = 0;
        for (int r = 0; r < count; r++) {
            int i = selection.index(r);
            for (int j = 0; j < n; j++) {
                deltas[r][j] = JointSpace.wrappedDifference(postures[i * n + j], query[j]);
            }
            System.arraycopy(positions, i * 3, targets[r], 0, 3);
            weights[r] = settings.weight(selection.distance(r), farthest);
            for (int c = 0; c < 3; c++) {
                double e = targets[r][c] - positions[nearest * 3 + c];
                spread += weights[r] * e * e;
            }
        }
        if (!(spread > 0)) {
            return Double.POSITIVE_INFINITY;
        }
        double[][] c = chord.view();
        double bestCost = Double.POSITIVE_INFINITY;
        for (int s = 0; s < STARTS && !(bestCost <= GOOD_MISS * GOOD_MISS * spread); s++) {
            start(c, positions, nearest * 3, s);
            double cost = solve(count);
            if (cost < bestCost) {
                bestCost = cost;
                System.arraycopy(params, 0, best, 0, unknowns);
            }
        }
        return Math.sqrt(bestCost / spread);
    }

    /** Sets the parameters to start {@code s}: axes perpendicular to the chord's columns at fixed angles. */
    private void start(double[][] c, double[] positions, int anchor, int s) {
        for (int j = 0; j < n; j++) {
            double cx = c[0][j];
            double cy = c[1][j];
            double cz = c[2][j];
            double norm = Math.sqrt(cx * cx + cy * cy + cz * cz);
            if (sliding[j]) {
                // a sliding joint moves the tip along its axis: the chord's column is that direction
                params[6 * j] = norm > 0 ? cx : 1;
                params[6 * j + 1] = norm > 0 ? cy : 0;
                params[6 * j + 2] = norm > 0 ? cz : 0;
                params[6 * j + 3] = 0;
                params[6 * j + 4] = 0;
                params[6 * j + 5] = 0;
                continue;
            }
            double[] u;
            double[] v;
            if (norm > 0) {
                double[] e = Math.abs(cx) < 0.6 * norm ? new double[] {1, 0, 0} : new double[] {0, 1, 0};
                u = unit(cross(new double[] {cx / norm, cy / norm, cz / norm}, e));
                v = cross(new double[] {cx / norm, cy / norm, cz / norm}, u);
            } else {
                u = new double[] {1, 0, 0};
                v = new double[] {0, 1, 0};
            }
            double phase = (s + 1) * 0.6180339887498949 + j * 0.41421356237309515;
            double angle = Math.PI * (phase - Math.floor(phase));
            double wx = Math.cos(angle) * u[0] + Math.sin(angle) * v[0];
            double wy = Math.cos(angle) * u[1] + Math.sin(angle) * v[1];
            double wz = Math.cos(angle) * u[2] + Math.sin(angle) * v[2];
            // p = x_a - c × ω, so that ω × (x_a - p) = c for c ⊥ ω
            params[6 * j] = wx;
            params[6 * j + 1] = wy;
            params[6 * j + 2] = wz;
            params[6 * j + 3] = positions[anchor] - (cy * wz - cz * wy);
            params[6 * j + 4] = positions[anchor + 1] - (cz * wx - cx * wz);
            params[6 * j + 5] = positions[anchor + 2] - (cx * wy - cy * wx);
        }
        System.arraycopy(positions, anchor, params, 6 * n, 3);
    }

    /** Levenberg-Marquardt from {@link #params}; returns the weighted squared miss reached (params hold it). */
    private double solve(int count) {
        double cost = cost(params, count);
        double mu = 1e-3;
        double[] residual = new double[3];
        for (int iteration = 0; iteration < ITERATIONS; iteration++) {
            for (double[] row : normal) {
                Arrays.fill(row, 0);
            }
            Arrays.fill(gradientRow, 0);
            for (int k = 0; k < count; k++) {
                derivatives(params, deltas[k], residual);
                double w = weights[k];
                for (int c = 0; c < 3; c++) {
                    double e = residual[c] - targets[k][c];
                    int base = c * unknowns;
                    for (int a = 0; a < unknowns; a++) {
                        double ja = block[base + a];
                        if (ja == 0) {
                            continue;
                        }
                        gradientRow[a] -= w * ja * e;
                        double[] row = normal[a];
                        for (int b = 0; b <= a; b++) {
                            row[b] += w * ja * block[base + b];
                        }
                    }
                }
            }
            boolean improved = false;
            for (int tries = 0; tries < 8 && !improved; tries++) {
                for (int a = 0; a < unknowns; a++) {
                    System.arraycopy(normal[a], 0, matrix[a], 0, a + 1);
                    matrix[a][a] += mu * normal[a][a] + 1e-12;
                }
                System.arraycopy(gradientRow, 0, rhs[0], 0, unknowns);
                if (Cholesky.solve(matrix, unknowns, rhs, 1)) {
                    for (int a = 0; a < unknowns; a++) {
                        trial[a] = params[a] + rhs[0][a];
                    }
                    double next = cost(trial, count);
                    if (next < cost) {
                        boolean converged = cost - next <= 1e-12 * cost;
                        System.arraycopy(trial, 0, params, 0, unknowns);
                        cost = next;
                        mu = Math.max(1e-12, mu / 3);
                        improved = true;
                        if (converged) {
                            return cost;
                        }
                        continue;
                    }
                }
                mu *= 4;
            }
            if (!improved) {
                break;
            }
        }
        return cost;
    }

    private double cost(double[] p, int count) {
        double s = 0;
        double[] y = tip;
        for (int k = 0; k < count; k++) {
            ChainLines.position(p, n, sliding, deltas[k], y);
            for (int c = 0; c < 3; c++) {
                double e = y[c] - targets[k][c];
                s += weights[k] * e * e;
            }
        }
        return s;
    }

    /**
     * The predicted tip at offset δ and its derivatives with respect to every unknown, into
     * {@link #block} (row c of 3, one column per unknown): y = Q<sub>j</sub> w<sub>j</sub> + const,
     * w<sub>j</sub> = p<sub>j</sub> + R<sub>j</sub>(z<sub>j</sub> − p<sub>j</sub>),
     * Q<sub>j</sub> = R<sub>1</sub> ··· R<sub>j−1</sub>.
     */
    private void derivatives(double[] p, double[] delta, double[] out) {
        // points[j] = T_j ... T_n x_a (points[n] = x_a), rotations[j] = R_j
        ChainLines.carry(p, n, sliding, delta, rotations, points);
        out[0] = points[0][0];
        out[1] = points[0][1];
        out[2] = points[0][2];
        // prefix[j] = Q_j = R_0 ... R_{j-1}
        double[] q0 = prefix[0];
        Arrays.fill(q0, 0);
        q0[0] = 1;
        q0[4] = 1;
        q0[8] = 1;
        for (int j = 0; j < n; j++) {
            multiply(prefix[j], rotations[j], prefix[j + 1]);
        }
        Arrays.fill(block, 0);
        for (int j = 0; j < n; j++) {
            double raw0 = p[6 * j];
            double raw1 = p[6 * j + 1];
            double raw2 = p[6 * j + 2];
            double length = Math.sqrt(raw0 * raw0 + raw1 * raw1 + raw2 * raw2);
            double[] w = {raw0 / length, raw1 / length, raw2 / length};
            if (sliding[j]) {
                // d(z + δ ŵ)/dω = δ (I - ŵŵᵀ) / |ω|; the point does not enter
                for (int a = 0; a < 3; a++) {
                    for (int b = 0; b < 3; b++) {
                        local[6 * a + b] = delta[j] * ((a == b ? 1 : 0) - w[a] * w[b]) / length;
                        local[6 * a + 3 + b] = 0;
                    }
                }
                blockColumns(prefix[j], j);
                continue;
            }
            double c = Math.cos(delta[j]);
            double s = Math.sin(delta[j]);
            double vx = points[j + 1][0] - p[6 * j + 3];
            double vy = points[j + 1][1] - p[6 * j + 4];
            double vz = points[j + 1][2] - p[6 * j + 5];
            double dot = w[0] * vx + w[1] * vy + w[2] * vz;
            double t = 1 - c;
            double[] v = {vx, vy, vz};
            // d(Rv)/dŵ = -s [v]x + t (dot I + ŵ vᵀ); then times (I - ŵŵᵀ) / |ω|
            double[] m = turn;
            m[0] = 0;
            m[1] = s * v[2];
            m[2] = -s * v[1];
            m[3] = -s * v[2];
            m[4] = 0;
            m[5] = s * v[0];
            m[6] = s * v[1];
            m[7] = -s * v[0];
            m[8] = 0;
            for (int a = 0; a < 3; a++) {
                for (int b = 0; b < 3; b++) {
                    m[3 * a + b] += t * ((a == b ? dot : 0) + w[a] * v[b]);
                }
            }
            double[] dw = axisTurn;
            for (int a = 0; a < 3; a++) {
                for (int b = 0; b < 3; b++) {
                    double sum = 0;
                    for (int e = 0; e < 3; e++) {
                        sum += m[3 * a + e] * ((e == b ? 1 : 0) - w[e] * w[b]);
                    }
                    dw[3 * a + b] = sum / length;
                }
            }
            double[] r = rotations[j];
            for (int a = 0; a < 3; a++) {
                for (int b = 0; b < 3; b++) {
                    local[6 * a + b] = dw[3 * a + b];
                    local[6 * a + 3 + b] = (a == b ? 1 : 0) - r[3 * a + b];
                }
            }
            blockColumns(prefix[j], j);
        }
        // d y / d x_a = Q_n
        double[] qn = prefix[n];
        for (int a = 0; a < 3; a++) {
            for (int b = 0; b < 3; b++) {
                block[a * unknowns + 6 * n + b] = qn[3 * a + b];
            }
        }
    }

    /** Writes joint j's six columns of {@link #block}: Q<sub>j</sub> times {@link #local}. */
    private void blockColumns(double[] q, int j) {
        for (int a = 0; a < 3; a++) {
            for (int col = 0; col < 6; col++) {
                block[a * unknowns + 6 * j + col] = q[3 * a] * local[col] + q[3 * a + 1] * local[6 + col]
                        + q[3 * a + 2] * local[12 + col];
            }
        }
    }

    private static void multiply(double[] a, double[] b, double[] out) {
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
            }
        }
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    private static double[] unit(double[] a) {
        double m = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        return new double[] {a[0] / m, a[1] / m, a[2] / m};
    }
}
