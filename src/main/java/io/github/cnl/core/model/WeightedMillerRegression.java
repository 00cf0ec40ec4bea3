package io.github.cnl.core.model;

import java.util.Arrays;
import java.util.Objects;

/**
 * Weighted least squares with intercept by Miller's AS 274 (A. J. Miller, "Algorithm AS 274: Least
 * squares routines to supplement those of Gentleman", JRSS C 41(2), 458-478, 1992): rows enter one at
 * a time into Gentleman's square-root-free orthogonal reduction {@code X = Q sqrt(D) R}, and the fit
 * gives only the coefficients {@code a_0, a_1, ..., a_n} of {@code y = a_0 + sum a_i x_i}.
 *
 * <p>A row of weight {@code w} counts as {@code w} identical rows. With unit weights the arithmetic is
 * that of Commons Math 3.6.1's {@code MillerUpdatingRegression} with intercept and its default
 * tolerance, operation for operation (its guarded addition, its tolerances, its singularity check and
 * its back substitution), so {@link #estimates} is bit-identical to its
 * {@code addObservations(rows, labels)} then {@code regress().getParameterEstimates()}; nothing else is
 * computed (no covariance, no inverse, no result object).
 *
 * <p>Lean by design: the work arrays are sized once, a row is read from the caller's array at an
 * offset, and {@link #clear()} makes the instance ready for the next fit, so a learner can serve every
 * update with one instance and no allocation. Not thread-safe.
 *
 * <p>Singular designs, as in Commons Math: a column whose reduced diagonal falls below its tolerance
 * (a column that is a linear combination of the previous ones, the intercept included) has a NaN
 * estimate in {@link #estimates}; {@link #fit} then reports failure and leaves its target unchanged,
 * which is what the tests' reference update through Commons Math does when its estimates are not all finite.
 */
final class WeightedMillerRegression {

    /** The largest number of regressors (the triangle R then holds 5 * 10^7 values). */
    public static final int MAX_DIMENSION = 10_000;

    /** The relative precision of the guarded addition and of the tolerances: 2^-53. */
    static final double EPSILON = 0x1.0p-53;
    /** The least {@code |b|} whose product by {@link #EPSILON} is a normal double: 2^-969. */
    private static final double MIN_EXACT_DIVISOR = 0x1.0p-969;

    private final int dimension;
    private final int columns;
    /** Row multipliers of the reduction (the diagonal D). */
    private final double[] d;
    /** Reduced right-hand side (the projections of y). */
    private final double[] rhs;
    /** Strict upper triangle of the unit triangular R, row by row. */
    private final double[] r;
    /** Singularity tolerance of each column. */
    private final double[] tol;
    /** Square roots of the row multipliers, for the tolerances and the singularity check. */
    private final double[] sqrtD;
    /** The row being included (its intercept column unused); overwritten by the reduction. */
    private final double[] row;
    /** The projections of a singular column, re-included into the rows below it. */
    private final double[] singular;
    /** Columns found linearly dependent by the last fit. */
    private final boolean[] dependent;
    /** The estimates of the last fit. */
    private final double[] beta;
    private long rows;

    /**
     * @param dimension the number of regressors n in [1, {@value #MAX_DIMENSION}], the intercept not counted
     *     (n + 1 coefficients)
     * @throws IllegalArgumentException if {@code dimension} is out of that range
     */
    public WeightedMillerRegression(int dimension) {
        if (dimension < 1 || dimension > MAX_DIMENSION) {
            throw new IllegalArgumentException("dimension must be in [1, " + MAX_DIMENSION + "], got " + dimension);
        }
        this.dimension = dimension;
        this.columns = dimension + 1;
        d = new double[columns];
        rhs = new double[columns];
        r = new double[columns * (columns - 1) / 2];
        tol = new double[columns];
        sqrtD = new double[columns];
        row = new double[columns];
        singular = new double[columns];
        dependent = new boolean[columns];
        beta = new double[columns];
    }

    /** @return the number of regressors n */
    public int dimension() {
        return dimension;
    }

    /** @return the number of coefficients n + 1 */
    public int coefficientCount() {
        return columns;
    }

    /** @return the number of rows added since construction or the last {@link #clear()} */
    public long rows() {
        return rows;
    }

    /** Forgets every row: the instance is as new, without allocating. */
    public void clear() {
        Arrays.fill(d, 0.0);
        Arrays.fill(rhs, 0.0);
        Arrays.fill(r, 0.0);
        Arrays.fill(dependent, false);
        rows = 0;
    }

    /**
     * Adds a row of unit weight.
     *
     * @param x holds the n regressors at {@code x[offset], ..., x[offset + n - 1]} (not modified)
     * @param offset where the row starts in {@code x}
     * @param y the regressand
     * @throws IllegalArgumentException as {@link #addRow(double[], int, double, double)}
     */
    public void addRow(double[] x, int offset, double y) {
        addRow(x, offset, y, 1.0);
    }

    /**
     * Adds a row that counts as {@code weight} identical rows.
     *
     * @param x holds the n regressors at {@code x[offset], ..., x[offset + n - 1]} (not modified)
     * @param offset where the row starts in {@code x}
     * @param y the regressand, finite
     * @param weight the row's weight, finite and &gt; 0
     * @throws NullPointerException if {@code x} is null
     * @throws IllegalArgumentException if the row does not fit in {@code x} from {@code offset}, or a
     *     value is not finite, or the weight is not finite and positive; the regression is unchanged
     */
    public void addRow(double[] x, int offset, double y, double weight) {
        Objects.requireNonNull(x, "x");
        if (x.length < dimension) {
            throw new IllegalArgumentException("x must hold at least " + dimension + " regressors, got an array of "
                    + x.length);
        }
        if (offset < 0 || offset > x.length - dimension) {
            throw new IllegalArgumentException("offset must be in [0, " + (x.length - dimension)
                    + "] for " + dimension + " regressors in an array of " + x.length + ", got " + offset);
        }
        if (!(weight > 0 && weight < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("weight must be finite and > 0, got " + weight);
        }
        if (!Double.isFinite(y)) {
            throw new IllegalArgumentException("y must be finite, got " + y);
        }
        for (int i = 0; i < dimension; i++) {
            if (!Double.isFinite(x[offset + i])) {
                throw new IllegalArgumentException("regressor " + i + " must be finite, got " + x[offset + i]);
            }
        }
        includeRow(x, offset, weight, y);
        rows++;
    }

    /**
     * {@link #addRow(double[], int, double, double)} for a caller that has checked the row already:
     * {@code x} holds n finite regressors from {@code offset}, {@code y} is finite and {@code weight}
     * finite and &gt; 0. The same arithmetic, without the checks (a model update checks each
     * situation once, not once per repetition and per output).
     */
    void addCheckedRow(double[] x, int offset, double y, double weight) {
        includeRow(x, offset, weight, y);
        rows++;
    }

    /**
     * The least-squares coefficients, when the fit succeeds.
     *
     * <p>Like Commons Math's {@code regress()}, this ends with the singularity check, which rewrites
     * the reduction; rows may still be added afterwards, as there, but the usual cycle is
     * {@link #clear()}, rows, one fit.
     *
     * @param coefficients receives {@code a_0, ..., a_n} (n + 1 values) if the fit succeeds, else is
     *     left unchanged
     * @return {@code true} if there were more rows than coefficients and every estimate is finite;
     *     {@code false} for too few rows (where Commons Math throws) or a singular or overflowing fit
     *     (where its estimates are NaN or infinite)
     * @throws NullPointerException if {@code coefficients} is null
     * @throws IllegalArgumentException if {@code coefficients} does not hold n + 1 values
     */
    public boolean fit(double[] coefficients) {
        checkTarget(coefficients);
        if (rows <= columns) {
            return false;
        }
        solve();
        for (double a : beta) {
            if (!Double.isFinite(a)) {
                return false;
            }
        }
        System.arraycopy(beta, 0, coefficients, 0, columns);
        return true;
    }

    /**
     * The raw estimates, exactly as Commons Math's {@code regress().getParameterEstimates()} gives
     * them: NaN for a linearly dependent column. Rewrites the reduction as {@link #fit} does.
     *
     * @param estimates receives {@code a_0, ..., a_n} (n + 1 values)
     * @throws NullPointerException if {@code estimates} is null
     * @throws IllegalArgumentException if {@code estimates} does not hold n + 1 values
     * @throws IllegalStateException if there are not more rows than coefficients (nothing is written)
     */
    public void estimates(double[] estimates) {
        checkTarget(estimates);
        if (rows <= columns) {
            throw new IllegalStateException("a fit of " + columns + " coefficients needs more than " + columns
                    + " rows, got " + rows);
        }
        solve();
        System.arraycopy(beta, 0, estimates, 0, columns);
    }

    private void checkTarget(double[] target) {
        Objects.requireNonNull(target, "coefficients");
        if (target.length != columns) {
            throw new IllegalArgumentException("coefficients must hold " + columns + " values, got " + target.length);
        }
    }

    private void solve() {
        setTolerances();
        checkSingularities();
        backSubstitute();
    }

    /**
     * Includes the row {@code (1, src[offset], ..., src[offset + n - 1])} of positive weight: the
     * intercept column is reduced while the row is read from the caller's array into the working row,
     * with Commons Math's operations less its products by {@code x_0 = 1}, which are exact; the other
     * columns follow in {@link #include}.
     */
    private void includeRow(double[] src, int offset, double weight, double y) {
        double d0 = d[0];
        if (d0 == 0.0) {
            // A fresh pivot absorbs the whole row; what would remain of it is never used.
            d[0] = weight;
            System.arraycopy(src, offset, r, 0, dimension);
            rhs[0] = y;
            return;
        }
        double dp = guardedAdd(d0, weight);
        double w = weight;
        if (ratioAboveEpsilon(weight, d0)) {
            w = (d0 * weight) / dp;
        }
        d[0] = dp;
        for (int k = 1; k < columns; k++) {
            double xk = src[offset + k - 1];
            double rk = r[k - 1];
            row[k] = guardedAdd(xk, -rk);
            r[k - 1] = guardedAdd(d0 * rk, weight * xk) / dp;
        }
        double rest = guardedAdd(y, -rhs[0]);
        rhs[0] = guardedAdd(d0 * rhs[0], weight * y) / dp;
        include(row, 1, w, rest, columns - 1);
    }

    /**
     * Gentleman's update of the reduction with one row (AS 75.1 as AS 274 states it), in Commons
     * Math's order of operations, from column {@code from} on ({@code start} being where that column's
     * row of R starts). The row is overwritten.
     */
    private void include(double[] x, int from, double weight, double y0, int start) {
        double w = weight;
        double y = y0;
        int next = start;
        for (int i = from; i < columns; i++) {
            if (w == 0.0) {
                return;
            }
            double xi = x[i];
            if (xi == 0.0) {
                next += columns - i - 1;
                continue;
            }
            double di = d[i];
            double wxi = w * xi;
            double negXi = -xi;
            if (di != 0.0) {
                double dpi = guardedAdd(di, wxi * xi);
                if (ratioAboveEpsilon(wxi * xi, di)) {
                    w = (di * w) / dpi;
                }
                d[i] = dpi;
                for (int k = i + 1; k < columns; k++, next++) {
                    double xk = x[k];
                    double rk = r[next];
                    x[k] = guardedAdd(xk, negXi * rk);
                    r[next] = guardedAdd(di * rk, wxi * xk) / dpi;
                }
                double yi = y;
                y = guardedAdd(yi, negXi * rhs[i]);
                rhs[i] = guardedAdd(di * rhs[i], wxi * yi) / dpi;
            } else {
                // A fresh pivot: the row is absorbed entirely and nothing remains for the next columns.
                d[i] = wxi * xi;
                w = 0.0;
                for (int k = i + 1; k < columns; k++, next++) {
                    double xk = x[k];
                    x[k] = guardedAdd(xk, negXi * r[next]);
                    r[next] = xk / xi;
                }
                double yi = y;
                y = guardedAdd(yi, negXi * rhs[i]);
                rhs[i] = yi / xi;
            }
        }
    }

    /**
     * {@code Math.abs(a / b) > EPSILON}, the same answer for every pair of doubles, without the
     * division when {@code |b| >= 2^-969}: then {@code t = |b| 2^-53} is exact and normal, and the
     * rounded quotient exceeds 2^-53 exactly when {@code |a| > t} (a quotient above 2^-53 by less than
     * half its ulp would need {@code |a|} strictly between {@code t} and the next double, where no
     * double lies; one at most 2^-53 rounds to at most 2^-53). Infinities and NaN answer as the
     * division does. The row updates are bound by their divisions; this spares one per column.
     */
    static boolean ratioAboveEpsilon(double a, double b) {
        double absB = Math.abs(b);
        if (absB >= MIN_EXACT_DIVISOR) {
            return Math.abs(a) > absB * EPSILON;
        }
        return Math.abs(a / b) > EPSILON;
    }

    /**
     * {@code a + b}, except that an addend at most 2^-53 times the other in magnitude is dropped:
     * Commons Math's {@code smartAdd}, with the same answer for every pair of doubles (NaN, infinities
     * and zeros included, where it answers {@code b} on a tie). Written so that the usual case, two
     * addends within 2^53 of each other, takes two well-predicted branches instead of first asking
     * which addend is the larger, a coin toss that cost half the time of a row.
     */
    static double guardedAdd(double a, double b) {
        double absA = Math.abs(a);
        double absB = Math.abs(b);
        if (absB > absA * EPSILON && absA > absB * EPSILON) {
            return a + b;
        }
        return absA > absB ? a : b;
    }

    /** AS 274's TOLSET with Commons Math's default tolerance 2^-53. */
    private void setTolerances() {
        for (int i = 0; i < columns; i++) {
            sqrtD[i] = Math.sqrt(d[i]);
        }
        tol[0] = EPSILON * sqrtD[0];
        for (int col = 1; col < columns; col++) {
            int pos = col - 1;
            double total = sqrtD[col];
            for (int k = 0; k < col; k++) {
                total += Math.abs(r[pos]) * sqrtD[k];
                pos += columns - k - 2;
            }
            tol[col] = EPSILON * total;
        }
    }

    /**
     * AS 274's SING as Commons Math implements it: small elements of R are zeroed (Commons Math skips
     * the row just above the diagonal, and so does this), and a column whose diagonal is below its
     * tolerance is marked dependent, its row cleared and its projections re-included below it.
     */
    private void checkSingularities() {
        // sqrtD still holds the square roots setTolerances took of the diagonal before any change.
        for (int col = 0; col < columns; col++) {
            double t = tol[col];
            int pos = col - 1;
            for (int k = 0; k < col - 1; k++) {
                if (Math.abs(r[pos]) * sqrtD[k] < t) {
                    r[pos] = 0.0;
                }
                pos += columns - k - 2;
            }
            dependent[col] = false;
            if (sqrtD[col] < t) {
                dependent[col] = true;
                if (col < columns - 1) {
                    Arrays.fill(singular, 0.0);
                    int start = col * (columns + columns - col - 1) / 2;
                    for (int k = col + 1, at = start; k < columns; k++, at++) {
                        singular[k] = r[at];
                        r[at] = 0.0;
                    }
                    double y = rhs[col];
                    double weight = d[col];
                    d[col] = 0.0;
                    rhs[col] = 0.0;
                    include(singular, 0, weight, y, 0);
                }
            }
        }
    }

    /** AS 274's REGCF for all columns, then NaN for the dependent ones as Commons Math reports them. */
    private void backSubstitute() {
        boolean rankDeficient = false;
        for (int i = columns - 1; i >= 0; i--) {
            if (Math.sqrt(d[i]) < tol[i]) {
                beta[i] = 0.0;
                d[i] = 0.0;
                rankDeficient = true;
            } else {
                double b = rhs[i];
                int at = i * (columns + columns - i - 1) / 2;
                for (int j = i + 1; j < columns; j++, at++) {
                    b = guardedAdd(b, -r[at] * beta[j]);
                }
                beta[i] = b;
            }
        }
        if (rankDeficient) {
            for (int i = 0; i < columns; i++) {
                if (dependent[i]) {
                    beta[i] = Double.NaN;
                }
            }
        }
    }
}
