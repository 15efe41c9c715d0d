# The volume stage (issue 3, item 3): a MetaImage (.mha, .mhd) to an ImageVolume, so that any
# chain can start from a volume file as well as from a DICOM folder. libpipeline does the reading.
hes_add_plugin(volume_stage SOURCES VolumeStage.cpp LIBRARIES pipeline)
