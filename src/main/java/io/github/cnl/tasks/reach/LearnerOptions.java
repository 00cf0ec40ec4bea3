package io.github.cnl.tasks.reach;

import io.github.cnl.core.LearnerConfig;
import java.util.Objects;
import java.util.function.UnaryOperator;

/**
 * Applies a user's learner options (the update's weighting, the neighbourhood cap, any setting
 * beyond a learner's parameters) to the configuration those parameters give, and checks that the
 * options kept what the learner's role fixes: its numbers of perceptions and outputs.
 */
final class LearnerOptions {

    private LearnerOptions() {
    }

    /**
     * @param options the options, not null, returning a configuration
     * @param base the configuration the learner's parameters give
     * @return the configuration with the options
     * @throws IllegalArgumentException if the options gave no configuration or changed the
     *     perceptions or outputs
     */
    static LearnerConfig apply(UnaryOperator<LearnerConfig> options, LearnerConfig base) {
        Objects.requireNonNull(options, "options");
        LearnerConfig config = options.apply(base);
        if (config == null) {
            throw new IllegalArgumentException("learner options gave no configuration");
        }
        if (config.perceptions() != base.perceptions() || config.outputs() != base.outputs()) {
            throw new IllegalArgumentException("learner options must keep the learner's " + base.perceptions()
                    + " perceptions and " + base.outputs() + " outputs, got " + config.perceptions() + " and "
                    + config.outputs());
        }
        return config;
    }
}
