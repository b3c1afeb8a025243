# The people around the robot with their emotions, as people_msgs/People is to people_msgs/Person.
Header header
EmotionPerson[] people
