package io.github.cnl.reach;

import java.util.Objects;

/**
 * The reference provider: a weighted local affine fit of the stored positions on the postures
 * nearest in joint space ({@link FitSettings}), slopes only (the fitted intercept is as wrong as the
 * nearest neighbour; the reaching methods anchor at observed positions instead). Its support is the
 * distance to the farthest situation used. It sees every situation the store learns, as it comes.
 * Not thread-safe.
 */
final class SampleJacobian implements JacobianProvider {

    private final SampleStore samples;
    private final FitSettings settings;
    private final NearestSelection selection;
    private final WeightedAffineFit fit;
    private final double[][] slopes;

    /**
     * @param samples the stored situations (read at each call, so later additions count)
     * @param settings how many neighbours, their weights and the ridge
     */
    public SampleJacobian(SampleStore samples, FitSettings settings) {
        this.samples = Objects.requireNonNull(samples, "samples");
        this.settings = Objects.requireNonNull(settings, "settings");
        this.selection = new NearestSelection(settings.neighbors());
        this.fit = new WeightedAffineFit(samples.joints(), samples.taskDimension(), settings.neighbors());
        this.slopes = new double[samples.taskDimension()][samples.joints()];
    }

    @Override
    public int joints() {
        return samples.joints();
    }

    @Override
    public int taskDimension() {
        return samples.taskDimension();
    }

    /** @return the fit's settings */
    public FitSettings settings() {
        return settings;
    }

    /**
     * @throws IllegalStateException if fewer than 2 situations are stored
     */
    @Override
    public LocalJacobian at(double[] posture) {
        int n = samples.joints();
        int d = samples.taskDimension();
        Vectors.check(posture, n, "posture");
        if (samples.size() < 2) {
            throw new IllegalStateException("a local fit needs >= 2 stored situations, got " + samples.size());
        }
        double[] query = JointSpace.wrapped(posture);
        selection.reset(Math.min(settings.neighbors(), samples.size()));
        samples.nearestPostures(query, selection);
        double[] postures = samples.wrappedPosturesView();
        double[] positions = samples.positionsView();
        double farthest = selection.distance(selection.size() - 1);
        fit.clear();
        for (int r = 0; r < selection.size(); r++) {
            int i = selection.index(r);
            double[] offset = fit.nextOffset();
            for (int j = 0; j < n; j++) {
                offset[j] = JointSpace.wrappedDifference(postures[i * n + j], query[j]);
            }
            double[] values = fit.nextValues();
            System.arraycopy(positions, i * d, values, 0, d);
            fit.add(settings.weight(selection.distance(r), farthest), null);
        }
        fit.solve(settings.ridge(), 0, slopes);
        return new LocalJacobian(slopes, support(farthest));
    }

    /**
     * @param farthestSquared the squared distance of the farthest point of a fit
     * @return its support radius: that distance
     */
    static double support(double farthestSquared) {
        return Math.sqrt(farthestSquared);
    }
}
