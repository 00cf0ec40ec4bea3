package io.github.cnl.studies;


/**
 * Runs one learning episode of the arm study, the episode of {@link ArmStudies#sweep}; called
 * from several threads at once, so it must keep no shared state.
 */
@FunctionalInterface
public interface EpisodeRunner {

    /**
     * Runs one episode.
     *
     * @param parameters its parameters, seed included
     * @return its result
     */
    EpisodeResult run(EpisodeParameters parameters);

    /** {@return the arm study's episode, {@link LearningEpisode#run(EpisodeParameters)}} */
    static EpisodeRunner learning() {
        return LearningEpisode::run;
    }
}
