package io.github.cnl.core.model;

import java.util.Objects;
import java.util.random.RandomGenerator;

/**
 * The update with a weight of an affine model {@code f(P) = a_0 + sum a_i p_i} (docs/SPECIFICATION.md §7) on
 * the lean {@link WeightedMillerRegression}: the current model is represented by artificial
 * situations drawn around the centre of the validity box (each coordinate from a normal law of
 * standard deviation {@code sqrt((end_i - start_i) / 10)}) and labelled by it, the real situations
 * make up the fraction {@code w} of the fit, and the new coefficients are the least-squares fit with
 * intercept, in one of the two {@link UpdateWeighting} forms.
 *
 * <p>With {@link UpdateWeighting#ARTIFICIAL_SITUATIONS} the coefficients are bit-identical to those
 * of the tests' reference update (Commons Math's, row by row) for the same generator state: the same
 * draws, rows, order and arithmetic, output by output for a model of several outputs. One instance
 * serves every update of models of its dimension and allocates nothing once its buffer of artificial
 * vectors has grown to the largest update; it is not thread-safe (a learner owns one).
 *
 * <p><b>Not part of the stable API</b>: public only because the learner ({@code
 * io.github.cnl.core}) builds on it; it may change in any release (README, "Stable API").
 */
public final class AffineModelUpdate {

    /**
     * The largest magnitude a model may take over its box, 10<sup>200</sup>: 10<sup>100</sup> times the
     * largest value a learner learns; a fit beyond it is refused and the previous model kept, as a fit
     * that is not finite (docs/SPECIFICATION.md §7).
     */
    public static final double MAX_VALUE = 1e200;

    private final int dimension;
    private final UpdateWeighting weighting;
    private final WeightedMillerRegression regression;
    private final double[] centre;
    private final double[] spread;
    /** The box of the current update, for the check of a fit's values over it. */
    private final double[] boxStart;
    private final double[] boxEnd;
    /** The coefficients of a fit before they are checked and kept. */
    private final double[] candidate;
    /** The artificial perception vectors of the current update, row after row; grown, never shrunk. */
    private double[] drawn = new double[0];
    /** The weight of each real row in the current update. */
    private double realWeight;
    /** The repetitions of each real row in the current update. */
    private int repetitions;
    /** The units of the spread of each perception (live, owned by the caller), or null for the paper's. */
    private double[] spreadUnits;

    /**
     * An empty fit of {@code dimension} perceptions.
     *
     * @param dimension the number of perceptions n &ge; 1
     * @param weighting how the weight enters the fit
     * @throws IllegalArgumentException if {@code dimension} is out of
     *     {@link WeightedMillerRegression}'s range
     * @throws NullPointerException if {@code weighting} is null
     */
    public AffineModelUpdate(int dimension, UpdateWeighting weighting) {
        this.weighting = Objects.requireNonNull(weighting, "weighting");
        this.regression = new WeightedMillerRegression(dimension);
        this.dimension = dimension;
        centre = new double[dimension];
        spread = new double[dimension];
        boxStart = new double[dimension];
        boxEnd = new double[dimension];
        candidate = new double[dimension + 1];
    }

    /**
     * Reads the spread of the artificial situations in units of the given spans
     * ({@link ArtificialSpread#SPANS}) from now on, or in the data's own units (the paper's) if null.
     *
     * @param units n positive finite spans, read at every update (held, not copied, so a caller can
     *     update them in place), or null for the paper's spread
     * @throws IllegalArgumentException if {@code units} has not n values
     */
    public void spreadUnits(double[] units) {
        if (units != null && units.length != dimension) {
            throw new IllegalArgumentException("spread units must hold " + dimension + " values, got " + units.length);
        }
        this.spreadUnits = units;
    }

    /** {@return the number of perceptions n} */
    public int dimension() {
        return dimension;
    }

    /** {@return how the weight enters the fit} */
    public UpdateWeighting weighting() {
        return weighting;
    }

    /**
     * The number of artificial situations an update draws.
     *
     * @param count the number of real situations m &ge; 1
     * @param weight their weight w in (0, 1]
     * @return {@link MillerLocalModel#artificialCount} for the paper's form, {@code n + 2} for row weights
     */
    public int artificialCount(int count, double weight) {
        checkCountAndWeight(count, weight);
        return weighting == UpdateWeighting.ROW_WEIGHTS ? dimension + 2
                : MillerLocalModel.artificialCount(count, weight, dimension);
    }

    /**
     * The number of rows an update fits.
     *
     * @param count the number of real situations m &ge; 1
     * @param weight their weight w in (0, 1]
     * @return the artificial situations plus the real rows (each repetition counted)
     */
    public long rows(int count, double weight) {
        int artificial = artificialCount(count, weight);
        if (weighting == UpdateWeighting.ROW_WEIGHTS) {
            return artificial + (long) count;
        }
        return artificial + (long) count * MillerLocalModel.repetitions(artificial, count, weight);
    }

    /**
     * The weight of each real row against an artificial row of weight 1 in the
     * {@link UpdateWeighting#ROW_WEIGHTS} form.
     *
     * @param count the number of real situations m &ge; 1
     * @param weight their weight w in (0, 1]
     * @param dimension the number of perceptions n
     * @return {@code min((n + 2) w / (m (1 - w)), MAX_REPETITIONS)}
     */
    static double realRowWeight(int count, double weight, int dimension) {
        if (weight >= 1) {
            return MillerLocalModel.MAX_REPETITIONS;
        }
        return Math.min((dimension + 2) * weight / (count * (1 - weight)), MillerLocalModel.MAX_REPETITIONS);
    }

    /**
     * Updates {@code coefficients} so that the first {@code count} situations {@code (xs[k], ys[k])} make
     * up the fraction {@code weight} of the fit.
     *
     * @param coefficients the current model {@code a_0, ..., a_n}; receives the new one if the fit
     *     succeeds, else is left unchanged
     * @param xs perception vectors of n values (not modified)
     * @param ys their outputs (not modified)
     * @param count number of situations to use, in [1, min(xs.length, ys.length)]
     * @param weight their weight, in (0, 1]
     * @param start starts of the validity ranges, n finite values (not modified)
     * @param end ends of the validity ranges, n finite values, none below its start (not modified)
     * @param random the generator the artificial situations are drawn from (always consumed as in a
     *     successful update)
     * @return {@code true} if the fit succeeded; {@code false} if it was singular or not finite, or a
     *     situation or an artificial label was not finite (where Commons Math's answer is not a model)
     * @throws IllegalArgumentException if an array has the wrong length, a range is not finite or ends
     *     before it starts, or {@code count} or {@code weight} is out of range; nothing is drawn or changed
     * @throws NullPointerException if an argument is null
     */
    public boolean update(double[] coefficients, double[][] xs, double[] ys, int count, double weight,
            double[] start, double[] end, RandomGenerator random) {
        Objects.requireNonNull(ys, "ys");
        checkArguments(coefficients, xs, ys.length, count, weight, start, end, random);
        int artificial = draw(count, weight, start, end, random);
        for (int s = 0; s < count; s++) {
            if (!isFinite(xs[s], 0) || !Double.isFinite(ys[s])) {
                return false;
            }
        }
        return fit(coefficients, artificial, xs, null, ys, 0, count);
    }

    /**
     * Updates every output of {@code model} in place so that the first {@code count} situations
     * {@code (xs[s], ys[s])} make up the fraction {@code weight} of each output's fit: the artificial
     * situations are drawn once, in the order the tests' reference update draws them, and labelled by
     * each output's own function. With {@link UpdateWeighting#ARTIFICIAL_SITUATIONS} the new coefficients are
     * bit-identical to those of the tests' reference update for the same generator state.
     *
     * @param model a {@link MillerLocalModel} or an {@link AffineLocalModel} of n perceptions; an output
     *     whose fit fails keeps its function
     * @param xs perception vectors of n values (not modified)
     * @param ys their outputs, {@code ys[s][k]} for output k (not modified)
     * @param count number of situations to use, in [1, min(xs.length, ys.length)]
     * @param weight their weight, in (0, 1]
     * @param start starts of the validity ranges, n finite values (not modified)
     * @param end ends of the validity ranges, n finite values, none below its start (not modified)
     * @param random the generator the artificial situations are drawn from (always consumed as in a
     *     successful update)
     * @return the number of outputs whose fit failed (singular, not finite, or a situation or an
     *     artificial label not finite), 0 when every fit succeeded
     * @throws IllegalArgumentException if the model is of another kind or dimension, an array has the
     *     wrong length, a range is not finite or ends before it starts, or {@code count} or {@code weight}
     *     is out of range; nothing is drawn or changed
     * @throws NullPointerException if an argument is null
     */
    public int update(LocalModel model, double[][] xs, double[][] ys, int count, double weight, double[] start,
            double[] end, RandomGenerator random) {
        Objects.requireNonNull(model, "model");
        Objects.requireNonNull(ys, "ys");
        if (!(model instanceof MillerLocalModel) && !(model instanceof AffineLocalModel)) {
            throw new IllegalArgumentException("model must be a MillerLocalModel or an AffineLocalModel, got "
                    + model.getClass().getName());
        }
        if (model.dimension() != dimension) {
            throw new IllegalArgumentException("model must have " + dimension + " perceptions, got "
                    + model.dimension());
        }
        int outputs = model.outputs();
        checkArguments(coefficientsOf(model, 0), xs, ys.length, count, weight, start, end, random);
        for (int s = 0; s < count; s++) {
            if (ys[s] == null) {
                throw new NullPointerException("ys[" + s + "]");
            }
            if (ys[s].length < outputs) {
                throw new IllegalArgumentException("ys[" + s + "] must hold " + outputs + " outputs, got "
                        + ys[s].length);
            }
        }
        int artificial = draw(count, weight, start, end, random);
        for (int s = 0; s < count; s++) {
            if (!isFinite(xs[s], 0) || !isFinite(ys[s], 0, outputs)) {
                return outputs;
            }
        }
        int failed = 0;
        for (int k = 0; k < outputs; k++) {
            if (!fit(coefficientsOf(model, k), artificial, xs, ys, null, k, count)) {
                failed++;
            }
        }
        return failed;
    }

    private static double[] coefficientsOf(LocalModel model, int output) {
        return model instanceof MillerLocalModel single ? single.coefficientsView()
                : ((AffineLocalModel) model).output(output).coefficientsView();
    }

    /**
     * Sets the share of the real rows for {@code count} situations of weight {@code weight} and draws the
     * artificial perception vectors into {@link #drawn}, row after row.
     *
     * @return the number of artificial vectors drawn
     */
    private int draw(int count, double weight, double[] start, double[] end, RandomGenerator random) {
        int artificial = artificialCount(count, weight);
        if (weighting == UpdateWeighting.ROW_WEIGHTS) {
            realWeight = realRowWeight(count, weight, dimension);
            repetitions = 1;
        } else {
            realWeight = 1.0;
            repetitions = MillerLocalModel.repetitions(artificial, count, weight);
        }
        for (int i = 0; i < dimension; i++) {
            boxStart[i] = start[i];
            boxEnd[i] = end[i];
            centre[i] = (start[i] + end[i]) / 2;
            spread[i] = spreadUnits == null ? Math.sqrt((end[i] - start[i]) / 10)
                    : spreadUnits[i] * Math.sqrt((end[i] - start[i]) / spreadUnits[i] / 10);
        }
        long needed = (long) artificial * dimension;
        if (needed > drawn.length) {
            drawn = new double[(int) Math.min(Integer.MAX_VALUE - 8, Math.max(needed, 2L * drawn.length))];
        }
        for (int k = 0, at = 0; k < artificial; k++) {
            for (int i = 0; i < dimension; i++, at++) {
                drawn[at] = centre[i] + spread[i] * random.nextGaussian();
            }
        }
        return artificial;
    }

    /**
     * Fits one output on the artificial vectors of {@link #draw}, labelled by {@code coefficients}, and
     * the real situations (their values {@code ys[s][output]}, or {@code values[s]} when {@code ys} is
     * null, all known to be finite), writing the new coefficients if the fit succeeds.
     */
    private boolean fit(double[] coefficients, int artificial, double[][] xs, double[][] ys, double[] values,
            int output, int count) {
        regression.clear();
        for (int k = 0, at = 0; k < artificial; k++, at += dimension) {
            if (!isFinite(drawn, at)) {
                return false;
            }
            double label = predict(coefficients, drawn, at);
            if (!Double.isFinite(label)) {
                return false;
            }
            regression.addCheckedRow(drawn, at, label, 1.0);
        }
        for (int s = 0; s < count; s++) {
            double y = ys == null ? values[s] : ys[s][output];
            for (int r = 0; r < repetitions; r++) {
                regression.addCheckedRow(xs[s], 0, y, realWeight);
            }
        }
        if (!regression.fit(candidate) || !(largestValue(candidate, boxStart, boxEnd) <= MAX_VALUE)) {
            return false;
        }
        System.arraycopy(candidate, 0, coefficients, 0, candidate.length);
        return true;
    }

    /**
     * The largest magnitude an affine model takes over a box, {@code |f(centre)| + sum |a_i| halfWidth_i}.
     *
     * @param a the coefficients {@code a_0, ..., a_n} (not modified)
     * @param start the box's starts, n values (not modified)
     * @param end the box's ends, n values (not modified)
     * @return the largest magnitude, infinite or NaN if it overflows
     */
    public static double largestValue(double[] a, double[] start, double[] end) {
        double atCentre = a[0];
        double spread = 0;
        for (int i = 0; i < start.length; i++) {
            atCentre += a[i + 1] * (start[i] / 2 + end[i] / 2);
            spread += Math.abs(a[i + 1]) * (end[i] / 2 - start[i] / 2);
        }
        return Math.abs(atCentre) + spread;
    }

    /** {@link MillerLocalModel#predict}'s arithmetic on a coefficient array and a row at an offset. */
    private static double predict(double[] a, double[] p, int offset) {
        double y = a[0];
        for (int i = 1; i < a.length; i++) {
            y += a[i] * p[offset + i - 1];
        }
        return y;
    }

    /** Whether the {@code dimension} values of {@code x} from {@code offset} are finite. */
    private boolean isFinite(double[] x, int offset) {
        return isFinite(x, offset, dimension);
    }

    private static boolean isFinite(double[] x, int offset, int length) {
        for (int i = offset; i < offset + length; i++) {
            if (!Double.isFinite(x[i])) {
                return false;
            }
        }
        return true;
    }

    private static void checkCountAndWeight(int count, double weight) {
        if (count < 1) {
            throw new IllegalArgumentException("count must be >= 1, got " + count);
        }
        if (!(weight > 0 && weight <= 1)) {
            throw new IllegalArgumentException("weight must be in (0, 1], got " + weight);
        }
    }

    private void checkArguments(double[] coefficients, double[][] xs, int situations, int count, double weight,
            double[] start, double[] end, RandomGenerator random) {
        Objects.requireNonNull(coefficients, "coefficients");
        Objects.requireNonNull(xs, "xs");
        Objects.requireNonNull(start, "start");
        Objects.requireNonNull(end, "end");
        Objects.requireNonNull(random, "random");
        if (coefficients.length != dimension + 1) {
            throw new IllegalArgumentException("coefficients must hold " + (dimension + 1) + " values, got "
                    + coefficients.length);
        }
        checkCountAndWeight(count, weight);
        if (count > xs.length || count > situations) {
            throw new IllegalArgumentException("count must be at most the " + Math.min(xs.length, situations)
                    + " situations given, got " + count);
        }
        if (start.length != dimension || end.length != dimension) {
            throw new IllegalArgumentException("start and end must hold " + dimension + " values, got "
                    + start.length + " and " + end.length);
        }
        for (int i = 0; i < dimension; i++) {
            if (!(start[i] <= end[i]) || !Double.isFinite(start[i]) || !Double.isFinite(end[i])) {
                throw new IllegalArgumentException("range " + i + " must be finite with start <= end, got ["
                        + start[i] + ", " + end[i] + "]");
            }
        }
        for (int s = 0; s < count; s++) {
            if (xs[s] == null) {
                throw new NullPointerException("xs[" + s + "]");
            }
            if (xs[s].length != dimension) {
                throw new IllegalArgumentException("xs[" + s + "] must hold " + dimension + " perceptions, got "
                        + xs[s].length);
            }
        }
    }
}
