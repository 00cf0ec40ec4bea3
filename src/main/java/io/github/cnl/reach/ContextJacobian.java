package io.github.cnl.reach;

import java.util.Objects;

/**
 * The Jacobian that the context agents of a {@link ForwardModel} give at a posture: the contexts
 * whose centres are nearest to the posture (joint space, wrapped differences) pool what they hold
 * in one weighted local affine fit of the d coordinates ({@link FitSettings}). Where every context
 * holds one situation and constant models (the learner's state from about 6 joints on without
 * cooperation), only their centres and values carry information: the fit is then a secant fit
 * through the neighbourhood. Where contexts have learnt slopes (each context's d models are the d
 * rows of a local Jacobian), {@link Pooling} says how those enter. Its support is the distance to
 * the farthest context used. Not thread-safe.
 */
final class ContextJacobian implements JacobianProvider {

    /** What the neighbouring contexts contribute to the fit. */
    enum Pooling {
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

    /**
     * @param model the learnt forward model (read at each call, so what it learns later counts)
     * @param settings how many contexts, their weights and the ridge
     * @param pooling what the contexts contribute
     */
    public ContextJacobian(ForwardModel model, FitSettings settings, Pooling pooling) {
        this.model = Objects.requireNonNull(model, "model");
        this.settings = Objects.requireNonNull(settings, "settings");
        this.pooling = Objects.requireNonNull(pooling, "pooling");
        this.selection = new NearestSelection(settings.neighbors());
        this.fit = new WeightedAffineFit(model.joints(), model.taskDimension(), settings.neighbors());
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
     * @throws IllegalStateException if the learner has fewer than 2 contexts
     */
    @Override
    public LocalJacobian at(double[] posture) {
        int n = model.joints();
        Vectors.check(posture, n, "posture");
        ContextMirror cloud = model.mirror();
        if (cloud.size() < 2) {
            throw new IllegalStateException("a pooled fit needs >= 2 contexts, the forward model has " + cloud.size());
        }
        double[] query = JointSpace.wrapped(posture);
        double farthest = select(cloud, query);
        double[][] matrix = pooling == Pooling.SLOPES ? meanSlopes(cloud, farthest) : null;
        if (matrix == null) {
            matrix = fitRows(cloud, query, farthest);
        }
        return new LocalJacobian(matrix, SampleJacobian.support(farthest));
    }

    /**
     * Selects the contexts nearest to a posture, taking a snapshot first if a context changed since
     * the view's last snapshot might be among them.
     *
     * @return the squared distance of the farthest selected
     */
    private double select(ContextMirror cloud, double[] query) {
        selection.reset(Math.min(settings.neighbors(), cloud.size()));
        cloud.nearest(query, selection);
        double farthest = selection.distance(selection.size() - 1);
        if (cloud.changedWithin(query, farthest)) {
            cloud.rebuild();
            selection.reset(Math.min(settings.neighbors(), cloud.size()));
            cloud.nearest(query, selection);
            farthest = selection.distance(selection.size() - 1);
        }
        return farthest;
    }

    private double[][] fitRows(ContextMirror cloud, double[] posture, double farthest) {
        int n = model.joints();
        int d = model.taskDimension();
        double[] centres = cloud.centresView();
        boolean withSlopes = pooling == Pooling.CENTRES_AND_SLOPES;
        fit.clear();
        for (int r = 0; r < selection.size(); r++) {
            int k = selection.index(r);
            double[] offset = fit.nextOffset();
            for (int j = 0; j < n; j++) {
                offset[j] = JointSpace.wrappedDifference(centres[k * n + j], posture[j]);
            }
            double[] values = fit.nextValues();
            for (int i = 0; i < d; i++) {
                values[i] = cloud.value(k, i);
            }
            fit.add(settings.weight(selection.distance(r), farthest), withSlopes ? cloud.slopesView(k) : null);
        }
        double h = settings.bandwidth() * Math.sqrt(farthest);
        double[][] rows = new double[d][n];
        fit.solve(settings.ridge(), h * h, rows);
        return rows;
    }

    private double[][] meanSlopes(ContextMirror cloud, double farthest) {
        int n = model.joints();
        int d = model.taskDimension();
        double[][] mean = new double[d][n];
        double total = 0;
        for (int r = 0; r < selection.size(); r++) {
            double[][] s = cloud.slopesView(selection.index(r));
            if (s != null) {
                double w = settings.weight(selection.distance(r), farthest);
                total += w;
                for (int i = 0; i < d; i++) {
                    for (int j = 0; j < n; j++) {
                        mean[i][j] += w * s[i][j];
                    }
                }
            }
        }
        if (total == 0) {
            return null;
        }
        for (int i = 0; i < d; i++) {
            for (int j = 0; j < n; j++) {
                mean[i][j] /= total;
            }
        }
        return mean;
    }
}
