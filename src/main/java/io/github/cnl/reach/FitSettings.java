package io.github.cnl.reach;

/**
 * How a local Jacobian is fitted over the situations or contexts nearest to a posture (joint space,
 * wrapped differences): how many take part, their Gaussian weights and the ridge on the slopes.
 *
 * @param neighbors how many of the nearest take part, &ge; 2 (the posture's own situation
 *     included when it is stored)
 * @param bandwidth the Gaussian weights' standard deviation as a fraction of the distance to the
 *     farthest of them: weight exp(−½ (δ / (bandwidth · δ<sub>max</sub>))²); finite and &gt; 0
 * @param ridge the penalty r on the squared slopes, rad², finite and &gt; 0
 */
public record FitSettings(int neighbors, double bandwidth, double ridge) {

    /**
     * The default: 16 points (the anchor and its 15 nearest), Gaussian width half the farthest
     * distance, ridge 1e-3 rad².
     */
    public static final FitSettings DEFAULT = new FitSettings(16, 0.5, 1e-3);

    /**
     * The default of a fit over the stored situations ({@link Reacher.JacobianSource#SAMPLES}): 64
     * points, the same width and ridge (docs/SPECIFICATION.md §14 says why more points than over
     * contexts).
     */
    public static final FitSettings SAMPLES_DEFAULT = new FitSettings(64, 0.5, 1e-3);

    /**
     * Validates the values.
     *
     * @param neighbors how many of the nearest take part, &ge; 2
     * @param bandwidth the Gaussian weights' width relative to the farthest distance, finite and &gt; 0
     * @param ridge the penalty on the squared slopes, rad², finite and &gt; 0
     * @throws IllegalArgumentException naming the first value out of its range
     */
    public FitSettings {
        if (neighbors < 2) {
            throw new IllegalArgumentException("neighbors must be >= 2, got " + neighbors);
        }
        if (!(bandwidth > 0) || !Double.isFinite(bandwidth)) {
            throw new IllegalArgumentException("bandwidth must be finite and > 0, got " + bandwidth);
        }
        if (!(ridge > 0) || !Double.isFinite(ridge)) {
            throw new IllegalArgumentException("ridge must be finite and > 0, got " + ridge);
        }
    }

    /**
     * @param squaredDistance a neighbour's squared joint-space distance
     * @param farthestSquared the farthest neighbour's squared distance
     * @return its Gaussian weight, in (0, 1]; 1 when every neighbour is at distance 0
     */
    double weight(double squaredDistance, double farthestSquared) {
        if (!(farthestSquared > 0)) {
            return 1;
        }
        return Math.exp(-0.5 * squaredDistance / (bandwidth * bandwidth * farthestSquared));
    }
}
