package io.github.cnl.tasks.reach;

import java.util.Objects;

/**
 * The Jacobian that the context agents of a {@link ForwardModel} give at a posture: for each
 * coordinate, the contexts of its learner whose centres are nearest to the posture (joint space,
 * wrapped differences) pool what they hold in a weighted local affine fit ({@link FitSettings}).
 * Where every context holds one situation and a constant model (the learner's state from about 6
 * joints on without cooperation), only their centres and values carry information: the fit is then
 * a secant fit through the neighbourhood. Where contexts have learnt slopes, {@link Pooling} says
 * how those enter. Its support is the distance to the farthest context used. When every
 * coordinate's learner holds contexts with the same centres, one neighbour search and one fit serve
 * all coordinates (the same result as one fit per coordinate). Not thread-safe.
 */
public final class ContextJacobian implements JacobianProvider {

    /** What the neighbouring contexts contribute to the fit. */
    public enum Pooling {
        /** Their centres and their models' values there: a weighted affine fit through those points. */
        CENTRES,
        /**
         * Their centres and values, and the slopes of their models where they are not constant, as a
         * prior pulling the fitted slopes towards them with the weight of a squared bandwidth.
         */
        CENTRES_AND_SLOPES,
        /**
         * The weighted mean of the slopes of the non-constant models among them; the centres' fit
         * where none has slopes.
         */
        SLOPES
    }

    private final ForwardModel model;
    private final FitSettings settings;
    private final Pooling pooling;
    private final NearestSelection selection;
    private final WeightedAffineFit fit;
    private final WeightedAffineFit sharedFit;
    private final double[][] row;
    private final double[][][] slopeRows;

    /**
     * @param model the learnt forward model (read at each call, so what it learns later counts)
     * @param settings how many contexts, their weights and the ridge
     * @param pooling what the contexts contribute
     */
    public ContextJacobian(ForwardModel model, FitSettings settings, Pooling pooling) {
        this.model = Objects.requireNonNull(model, "model");
        this.settings = Objects.requireNonNull(settings, "settings");
        this.pooling = Objects.requireNonNull(pooling, "pooling");
        this.selection = new NearestSelection(settings.neighbours());
        this.fit = new WeightedAffineFit(model.joints(), 1, settings.neighbours());
        this.sharedFit = new WeightedAffineFit(model.joints(), model.taskDimension(), settings.neighbours());
        this.row = new double[1][model.joints()];
        this.slopeRows = new double[settings.neighbours()][1][];
    }

    @Override
    public int joints() {
        return model.joints();
    }

    @Override
    public int taskDimension() {
        return model.taskDimension();
    }

    /** @return the fit's settings */
    public FitSettings settings() {
        return settings;
    }

    /** @return what the contexts contribute */
    public Pooling pooling() {
        return pooling;
    }

    /**
     * @throws IllegalStateException if a coordinate's learner has fewer than 2 contexts
     */
    @Override
    public LocalJacobian at(double[] posture) {
        int n = model.joints();
        int d = model.taskDimension();
        Vectors.check(posture, n, "posture");
        for (int i = 0; i < d; i++) {
            if (model.mirror(i).size() < 2) {
                throw new IllegalStateException("a pooled fit needs >= 2 contexts, output " + i + " has "
                        + model.mirror(i).size());
            }
        }
        double[] query = JointSpace.wrapped(posture);
        if (pooling == Pooling.CENTRES && d > 1 && model.sharedCentres()) {
            LocalJacobian shared = sharedFit(query);
            if (shared != null) {
                return shared;
            }
            if (model.sharedCentres()) {
                return sharedFit(query);
            }
        }
        double[][] matrix = new double[d][];
        double support = 0;
        for (int i = 0; i < d; i++) {
            ContextMirror cloud = model.mirror(i);
            double farthest = select(cloud, query);
            support = Math.max(support, SampleJacobian.support(farthest));
            matrix[i] = pooling == Pooling.SLOPES ? meanSlopes(cloud, farthest) : null;
            if (matrix[i] == null) {
                matrix[i] = fitRow(cloud, query, farthest);
            }
        }
        return new LocalJacobian(matrix, support);
    }

    /**
     * Selects the contexts of a view nearest to a posture, taking a snapshot first if a context
     * changed since the view's last snapshot might be among them.
     *
     * @return the squared distance of the farthest selected
     */
    private double select(ContextMirror cloud, double[] query) {
        selection.reset(Math.min(settings.neighbours(), cloud.size()));
        cloud.nearest(query, selection);
        double farthest = selection.distance(selection.size() - 1);
        if (cloud.changedWithin(query, farthest)) {
            cloud.rebuild();
            selection.reset(Math.min(settings.neighbours(), cloud.size()));
            cloud.nearest(query, selection);
            farthest = selection.distance(selection.size() - 1);
        }
        return farthest;
    }

    /**
     * One neighbour search and one fit for every coordinate, when their contexts have the same
     * centres.
     *
     * @return the Jacobian, or null if a view had to take a snapshot (the centres may then differ)
     */
    private LocalJacobian sharedFit(double[] posture) {
        int n = model.joints();
        int d = model.taskDimension();
        ContextMirror first = model.mirror(0);
        selection.reset(Math.min(settings.neighbours(), first.size()));
        first.nearest(posture, selection);
        double farthest = selection.distance(selection.size() - 1);
        boolean rebuilt = false;
        ContextMirror[] mirrors = new ContextMirror[d];
        for (int i = 0; i < d; i++) {
            mirrors[i] = model.mirror(i);
            if (mirrors[i].changedWithin(posture, farthest)) {
                mirrors[i].rebuild();
                rebuilt = true;
            }
        }
        if (rebuilt) {
            return null;
        }
        double[] centres = first.centresView();
        sharedFit.clear();
        for (int r = 0; r < selection.size(); r++) {
            int k = selection.index(r);
            double[] offset = sharedFit.nextOffset();
            for (int j = 0; j < n; j++) {
                offset[j] = JointSpace.wrappedDifference(centres[k * n + j], posture[j]);
            }
            double[] values = sharedFit.nextValues();
            for (int i = 0; i < d; i++) {
                values[i] = mirrors[i].value(k);
            }
            sharedFit.add(settings.weight(selection.distance(r), farthest), null);
        }
        double[][] matrix = new double[d][n];
        sharedFit.solve(settings.ridge(), 0, matrix);
        return new LocalJacobian(matrix, SampleJacobian.support(farthest));
    }

    private double[] fitRow(ContextMirror cloud, double[] posture, double farthest) {
        int n = model.joints();
        double[] centres = cloud.centresView();
        boolean withSlopes = pooling == Pooling.CENTRES_AND_SLOPES;
        fit.clear();
        for (int r = 0; r < selection.size(); r++) {
            int k = selection.index(r);
            double[] offset = fit.nextOffset();
            for (int j = 0; j < n; j++) {
                offset[j] = JointSpace.wrappedDifference(centres[k * n + j], posture[j]);
            }
            fit.nextValues()[0] = cloud.value(k);
            double[][] slopes = null;
            if (withSlopes && cloud.slopesView(k) != null) {
                slopes = slopeRows[r];
                slopes[0] = cloud.slopesView(k);
            }
            fit.add(settings.weight(selection.distance(r), farthest), slopes);
        }
        double h = settings.bandwidth() * Math.sqrt(farthest);
        fit.solve(settings.ridge(), h * h, row);
        return row[0].clone();
    }

    private double[] meanSlopes(ContextMirror cloud, double farthest) {
        int n = model.joints();
        double[] mean = new double[n];
        double total = 0;
        for (int r = 0; r < selection.size(); r++) {
            double[] s = cloud.slopesView(selection.index(r));
            if (s != null) {
                double w = settings.weight(selection.distance(r), farthest);
                total += w;
                for (int j = 0; j < n; j++) {
                    mean[j] += w * s[j];
                }
            }
        }
        if (total == 0) {
            return null;
        }
        for (int j = 0; j < n; j++) {
            mean[j] /= total;
        }
        return mean;
    }
}
