package io.github.cnl.experiment;

/** Thrown when one episode of a run fails; names the episode and carries the cause. */
final class EpisodeFailure extends RuntimeException {

    private static final long serialVersionUID = 1L;

    /**
     * @param planned the episode that failed
     * @param cause why
     */
    public EpisodeFailure(PlannedEpisode planned, Throwable cause) {
        super("episode " + planned.key() + " (seed " + planned.seed() + ") failed: " + cause, cause);
    }
}
