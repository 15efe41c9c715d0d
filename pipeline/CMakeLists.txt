# libpipeline and the stage plugins arrive with the Pipeline issues.
