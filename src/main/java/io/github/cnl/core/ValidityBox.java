package io.github.cnl.core;

/**
 * The validity ranges of a context agent: one closed interval {@code [start_i, end_i]} per
 * perception, with {@code start_i < end_i} always. Mutable, owned by one agent; moved only by the
 * agent's rules (a bad judgement's border move, an extension).
 */
final class ValidityBox {

    private final double[] start;
    private final double[] end;

    ValidityBox(double[] start, double[] end) {
        this.start = start.clone();
        this.end = end.clone();
    }

    /**
     * The box {@code [c_i - h_i, c_i + h_i]}; where {@code h_i} is below the resolution of doubles at
     * {@code c_i} (a value far from 0 in a small span), the range is widened to the neighbouring
     * doubles {@code [nextDown(c_i), nextUp(c_i)]}, so that start &lt; end always holds.
     */
    static ValidityBox centred(double[] centre, double[] halfWidths) {
        int n = centre.length;
        double[] s = new double[n];
        double[] e = new double[n];
        for (int i = 0; i < n; i++) {
            s[i] = Math.min(centre[i] - halfWidths[i], Math.nextDown(centre[i]));
            e[i] = Math.max(centre[i] + halfWidths[i], Math.nextUp(centre[i]));
        }
        return new ValidityBox(s, e);
    }

    int dimension() {
        return start.length;
    }

    double start(int i) {
        return start[i];
    }

    double end(int i) {
        return end[i];
    }

    double length(int i) {
        return end[i] - start[i];
    }

    double halfWidth(int i) {
        return (end[i] - start[i]) / 2;
    }

    double centre(int i) {
        return (start[i] + end[i]) / 2;
    }

    double[] starts() {
        return start.clone();
    }

    double[] ends() {
        return end.clone();
    }

    /** Read-only access for the model update, which does not modify the arrays. */
    double[] startsView() {
        return start;
    }

    double[] endsView() {
        return end;
    }

    boolean contains(double[] p) {
        for (int i = 0; i < start.length; i++) {
            if (p[i] < start[i] || p[i] > end[i]) {
                return false;
            }
        }
        return true;
    }

    /** @return whether the given perceptions (at {@code indices}) lie in their ranges */
    boolean contains(int[] indices, double[] values) {
        for (int k = 0; k < indices.length; k++) {
            int i = indices[k];
            if (values[k] < start[i] || values[k] > end[i]) {
                return false;
            }
        }
        return true;
    }

    boolean intersects(double[] lo, double[] hi) {
        for (int i = 0; i < start.length; i++) {
            if (end[i] < lo[i] || start[i] > hi[i]) {
                return false;
            }
        }
        return true;
    }

    void setStart(int i, double value) {
        start[i] = value;
    }

    void setEnd(int i, double value) {
        end[i] = value;
    }

    /** Grows every range that misses {@code p} just enough to include it. */
    void include(double[] p) {
        for (int i = 0; i < start.length; i++) {
            if (p[i] < start[i]) {
                start[i] = p[i];
            } else if (p[i] > end[i]) {
                end[i] = p[i];
            }
        }
    }

    /** @return whether including {@code p} keeps every range within {@code maxLength} */
    boolean canInclude(double[] p, double[] maxLength) {
        for (int i = 0; i < start.length; i++) {
            double s = Math.min(start[i], p[i]);
            double e = Math.max(end[i], p[i]);
            if (e - s > maxLength[i]) {
                return false;
            }
        }
        return true;
    }

    /**
     * Squared distance from {@code p} to the box over the perceptions {@code indices} (all when
     * null), each coordinate divided by {@code span[i]}; 0 inside.
     */
    double boxDistance2(int[] indices, double[] values, double[] span) {
        double d = 0;
        int count = indices == null ? start.length : indices.length;
        for (int k = 0; k < count; k++) {
            int i = indices == null ? k : indices[k];
            double v = values[k];
            double gap = v < start[i] ? start[i] - v : (v > end[i] ? v - end[i] : 0);
            gap /= span[i];
            d += gap * gap;
        }
        return d;
    }

    /** Squared scaled distance from {@code p} to the centre, over {@code indices} (all when null). */
    double centreDistance2(int[] indices, double[] values, double[] span) {
        double d = 0;
        int count = indices == null ? start.length : indices.length;
        for (int k = 0; k < count; k++) {
            int i = indices == null ? k : indices[k];
            double gap = (values[k] - centre(i)) / span[i];
            d += gap * gap;
        }
        return d;
    }
}
