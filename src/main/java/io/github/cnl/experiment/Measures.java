package io.github.cnl.experiment;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

/**
 * What an {@link EpisodeFunction} measured: one value per metric name, in the order given.
 * Built with {@link #builder()}.
 *
 * @param values the values by metric name (an unmodifiable copy)
 */
public record Measures(Map<String, Double> values) {

    /**
     * Copies the values.
     *
     * @param values the values by metric name
     */
    public Measures {
        values = Collections.unmodifiableMap(new LinkedHashMap<>(values));
    }

    /**
     * {@return its value}
     *
     * @param metric a metric name
     * @throws IllegalArgumentException if it was not measured
     */
    public double get(String metric) {
        Double v = values.get(metric);
        if (v == null) {
            throw new IllegalArgumentException("no metric " + metric + " among " + values.keySet());
        }
        return v;
    }

    /** {@return an empty builder} */
    public static Builder builder() {
        return new Builder();
    }

    /** Collects metric values; a name may be given once. */
    public static final class Builder {
        private final Map<String, Double> values = new LinkedHashMap<>();

        private Builder() {
        }

        /**
         * {@return this builder}
         *
         * @param metric the metric's name
         * @param value its value
         * @throws IllegalArgumentException if the name was already given
         */
        public Builder put(String metric, double value) {
            Objects.requireNonNull(metric, "metric");
            if (values.putIfAbsent(metric, value) != null) {
                throw new IllegalArgumentException("metric " + metric + " given twice");
            }
            return this;
        }

        /** {@return the measures} */
        public Measures build() {
            return new Measures(values);
        }
    }
}
